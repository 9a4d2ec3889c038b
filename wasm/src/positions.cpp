#include "positions.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>
#include <vector>

namespace phago {

namespace {

// One group's objects, all checked at the group's largest radius, on a grid of cells one
// diameter wide: a query of a circle no larger looks at 3 x 3 cells, and non-overlapping
// circles of one size put only a few in each cell, so the whole check is linear.
struct Group {
  double r = 0;
  std::vector<std::pair<double, double>> centres;
  std::function<std::string(size_t)> name;
  std::unordered_map<int64_t, std::vector<size_t>> grid;

  static int64_t key(int64_t ix, int64_t iy) { return ix * 4000037 + iy; }
  int64_t cellOf(double v) const { return int64_t(std::floor(v / (2 * r))); }

  // The first object of this group that a circle at (x, y) of radius `radius` <= r overlaps.
  long find(double x, double y, double radius) const {
    const int64_t ix = cellOf(x), iy = cellOf(y);
    for (int64_t dy = -1; dy <= 1; ++dy)
      for (int64_t dx = -1; dx <= 1; ++dx) {
        auto it = grid.find(key(ix + dx, iy + dy));
        if (it == grid.end()) continue;
        for (size_t o : it->second)
          if (std::hypot(x - centres[o].first, y - centres[o].second) < radius + r) return long(o);
      }
    return -1;
  }
};

std::string overlap(const std::string& a, const std::string& b) {
  return a + ": overlaps " + b + " (objects given by position must not overlap at their largest size)";
}

} // namespace

std::string checkPositions(const SceneSpec& s) {
  std::vector<Group> groups;
  auto add = [&](double r, const std::vector<std::pair<float, float>>& at, std::function<std::string(size_t)> name) {
    if (at.empty()) return;
    Group g;
    g.r = std::max(1e-3, r);
    for (const auto& p : at) g.centres.emplace_back(p.first, p.second);
    g.name = std::move(name);
    groups.push_back(std::move(g));
  };
  auto list = [](const char* kind, size_t group) {
    return [kind, group](size_t i) {
      return std::string(kind) + "[" + std::to_string(group) + "].at[" + std::to_string(i) + "]";
    };
  };
  for (size_t i = 0; i < s.amoebas.size(); ++i) {
    const AmoebaSpec& a = s.amoebas[i];
    add(double(a.radius) + a.chain.linkRadius, {{a.x, a.y}}, [i](size_t) { return "amoebas[" + std::to_string(i) + "]"; });
  }
  for (size_t g = 0; g < s.platelets.size(); ++g) add(s.platelets[g].radius.max, s.platelets[g].at, list("platelets", g));
  for (size_t g = 0; g < s.agar.size(); ++g) add(s.agar[g].radius.max, s.agar[g].at, list("agar", g));
  for (size_t g = 0; g < s.rigidCells.size(); ++g)
    add(0.5 * s.rigidCells[g].length.max, s.rigidCells[g].at, list("rigidCells", g));

  // Amoebas keep the rule they always had (the chain's centres inside the dish); every other
  // object must lie wholly inside.
  const double hw = 0.5 * s.dish.width, hh = 0.5 * s.dish.height;
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    Group& g = groups[gi];
    const double r = gi < s.amoebas.size() ? double(s.amoebas[gi].radius) : g.r;
    for (size_t i = 0; i < g.centres.size(); ++i) {
      const double x = g.centres[i].first, y = g.centres[i].second;
      if (std::fabs(x - s.dish.x) + r > hw || std::fabs(y - s.dish.y) + r > hh) return g.name(i) + ": lies outside the dish";
      const long o = g.find(x, y, g.r);
      if (o >= 0) return overlap(g.name(i), g.name(size_t(o)));
      g.grid[Group::key(g.cellOf(x), g.cellOf(y))].push_back(i);
    }
  }
  // Between groups: each object against every group of objects at least as large.
  for (size_t a = 0; a < groups.size(); ++a)
    for (size_t b = 0; b < groups.size(); ++b) {
      const Group &small = groups[a], &large = groups[b];
      const bool amoebaA = a < s.amoebas.size(), amoebaB = b < s.amoebas.size();
      if (a == b || amoebaA != amoebaB || small.r > large.r || (small.r == large.r && a > b)) continue;
      for (size_t i = 0; i < small.centres.size(); ++i) {
        const long o = large.find(small.centres[i].first, small.centres[i].second, small.r);
        if (o >= 0) return overlap(small.name(i), large.name(size_t(o)));
      }
    }
  return "";
}

} // namespace phago
