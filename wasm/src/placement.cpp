#include "placement.h"

#include <algorithm>
#include <cmath>

#include "rng.h"

namespace phago {

Placer::Placer(b2Vec2 min, b2Vec2 max, float cell) : min_(min), max_(max), cell_(cell) {
  nx_ = std::max(1, int(std::ceil((max.x - min.x) / cell)));
  ny_ = std::max(1, int(std::ceil((max.y - min.y) / cell)));
  grid_.resize(size_t(nx_) * ny_);
}

void Placer::reserve(b2Vec2 c, float r) {
  if (2 * r > cell_) {
    large_.push_back({c, r});
    return;
  }
  const int ix = std::clamp(int((c.x - min_.x) / cell_), 0, nx_ - 1);
  const int iy = std::clamp(int((c.y - min_.y) / cell_), 0, ny_ - 1);
  grid_[cellIndex(ix, iy)].push_back({c, r});
}

bool Placer::free(b2Vec2 c, float r, float clearance) const {
  for (const Circle& o : large_)
    if ((o.c - c).Length() < o.r + r + clearance) return false;
  const int ix = std::clamp(int((c.x - min_.x) / cell_), 0, nx_ - 1);
  const int iy = std::clamp(int((c.y - min_.y) / cell_), 0, ny_ - 1);
  for (int y = std::max(0, iy - 1); y <= std::min(ny_ - 1, iy + 1); ++y)
    for (int x = std::max(0, ix - 1); x <= std::min(nx_ - 1, ix + 1); ++x)
      for (const Circle& o : grid_[cellIndex(x, y)])
        if ((o.c - c).Length() < o.r + r + clearance) return false;
  return true;
}

bool Placer::place(Rng& rng, float r, float clearance, b2Vec2& out) {
  const float lo_x = min_.x + r + clearance, hi_x = max_.x - r - clearance;
  const float lo_y = min_.y + r + clearance, hi_y = max_.y - r - clearance;
  if (lo_x > hi_x || lo_y > hi_y) return false;
  for (int attempt = 0; attempt < 2000; ++attempt) {
    // Two statements: the order of evaluation of function arguments differs between compilers
    // (g++ and em++ disagree), and the same seed must give the same world in every build.
    const float x = rng.uniform(lo_x, hi_x);
    const float y = rng.uniform(lo_y, hi_y);
    const b2Vec2 c(x, y);
    if (free(c, r, clearance)) {
      reserve(c, r);
      out = c;
      return true;
    }
  }
  return false;
}

} // namespace phago
