#include "budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace phago {

namespace {

constexpr double kPi = 3.14159265358979;

// Heap bytes per item, measured with `phago_bench budget` (Box2D's block allocator, the dynamic
// tree's node array and LiquidFun's doubling buffers, rounded up).
constexpr double kBodyBytes = 190, kFixtureBytes = 200, kJointBytes = 230, kParticleBytes = 260,
                 kContactBytes = 330, kTouchingBytes = 250; // the solver's constraints of a touching pair
// Nanoseconds per item per step, measured the same way: dish-3000 (bodies, joints, pairs and
// 84,000 ring neighbours that touch: 41 ms a step) and rigid cells whose satellites each
// overlap 16 neighbours (6 cells, 82,000 such pairs: 0.88 s for the first step, 0.52 s later).
// A touching pair costs more the more neighbours its circles overlap.
constexpr double kBodyWork = 120, kJointWork = 120, kContactWork = 120, kParticleWork = 1000;
constexpr double kTouchingWork = 500, kTouchingWorkPerNeighbour = 1000;

// Circles of `radius` on a closed ring of `count` spaced `perimeter / count` apart, each
// overlapping its neighbours (Box2D makes a contact per overlapping pair of one body's circles):
// adds the pairs and their cost to `e`.
void addRing(Estimate& e, double count, double perimeter, double radius) {
  if (count <= 1) return;
  const double spacing = perimeter / count;
  const double each = std::min(count - 1, 2 * std::floor(2 * radius / std::max(1e-9, spacing)));
  const double pairs = count * each / 2;
  e.touching += pairs;
  e.contacts += pairs;
  e.work += pairs * (kTouchingWork + kTouchingWorkPerNeighbour * each);
}

Estimate finish(Estimate e) {
  e.bytes = e.bodies * kBodyBytes + e.fixtures * kFixtureBytes + e.joints * kJointBytes +
            e.particles * kParticleBytes + e.contacts * kContactBytes + e.touching * kTouchingBytes;
  e.work += e.bodies * kBodyWork + e.joints * kJointWork + e.contacts * kContactWork + e.particles * kParticleWork;
  return e;
}

double cellParticles(const AmoebaSpec& a, const QualitySpec& q) {
  const double r = double(a.cytoplasm.particleRadius) * q.particleScale;
  const double inner = std::max(0.0, double(a.radius) - a.chain.linkRadius);
  // LiquidFun fills a shape on a grid of 0.75 particle diameters.
  return std::min(1.0, double(a.cytoplasm.fill)) * kPi * inner * inner / (2.25 * r * r);
}

Estimate amoeba(const AmoebaSpec& a, const QualitySpec& q) {
  Estimate e;
  const double spacing = double(a.chain.linkSpacing) * q.linkScale;
  // As Amoeba::buildChain: the chain's rest length carries the membrane reserve.
  const double links = std::max(8.0, std::ceil(2 * kPi * a.radius * a.chain.reserve / spacing));
  e.bodies = e.fixtures = links;
  e.joints = 2 * links + (a.area.hold ? 1 : 0); // distance + rope per link, the area joint
  addRing(e, links, 2 * kPi * a.radius, a.chain.linkRadius);
  e.particles = cellParticles(a, q);
  e.contacts += 3 * e.particles; // particle pairs and particle-link contacts
  return finish(e);
}

Estimate platelet(const PlateletGroupSpec& g) {
  Estimate e;
  const double s = g.satellites, rest = std::max(0.1, double(g.radius.max) - g.satelliteRadius);
  e.bodies = s + 3; // kernel, interlayer, satellites, anchor
  e.fixtures = s + 2;
  e.joints = 3 * s + 1;
  addRing(e, s, 2 * kPi * rest, g.satelliteRadius);
  e.contacts += 2 * s; // and pairs with the interlayer and the kernel
  return finish(e);
}

Estimate rigidCell(const RigidCellGroupSpec& g) {
  Estimate e;
  const double r = g.satelliteRadius, half = 0.5 * g.length.max;
  const double a = std::max(0.01, half - r), b = std::max(0.01, half * g.aspect - r);
  const double perimeter = kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  const double n = 2 * std::max(4.0, std::ceil(perimeter / g.satelliteSpacing / 2));
  e.bodies = e.fixtures = 2 * n + 1;
  e.joints = 6 * n;
  addRing(e, n, perimeter, r);
  addRing(e, n, g.innerRing * perimeter, r);
  // The rings overlap each other when the gap between them is narrower than a satellite: about
  // as many pairs between the rings as within the inner one.
  if (2 * r > (1 - g.innerRing) * b) addRing(e, n, g.innerRing * perimeter, r);
  e.contacts += n; // and the kernel with the inner ring
  return finish(e);
}

Estimate agar() {
  Estimate e;
  e.bodies = e.fixtures = 1;
  return finish(e);
}

Estimate times(Estimate e, double k) {
  e.bodies *= k, e.fixtures *= k, e.joints *= k, e.particles *= k, e.contacts *= k, e.touching *= k;
  e.bytes *= k, e.work *= k;
  return e;
}

std::string grouped(double v) {
  char buf[32];
  snprintf(buf, sizeof buf, "%.0f", v);
  std::string s = buf, out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i && (s.size() - i) % 3 == 0) out += ',';
    out += s[i];
  }
  return out;
}

std::string megabytes(double bytes) {
  char buf[32];
  snprintf(buf, sizeof buf, "%.0f MB", bytes / (1 << 20));
  return buf;
}

struct Contributor {
  std::string name;
  double objects;
  Estimate estimate;
};

std::string describe(const Contributor& c) {
  const Estimate& e = c.estimate;
  return c.name + " (" + grouped(c.objects) + (c.objects == 1 ? " object: " : " objects: ") + grouped(e.bodies) +
         " bodies, " + grouped(e.joints) + " joints, " + grouped(e.particles) + " particles, " + grouped(e.contacts) +
         " contacts)";
}

} // namespace

Estimate& Estimate::operator+=(const Estimate& o) {
  bodies += o.bodies, fixtures += o.fixtures, joints += o.joints, particles += o.particles;
  contacts += o.contacts, touching += o.touching, bytes += o.bytes, work += o.work;
  return *this;
}

BudgetCheck checkBudget(const SceneSpec& s, const QualitySpec& q) {
  BudgetCheck out;
  std::vector<Contributor> parts;
  Estimate dish;
  dish.bodies = 1, dish.fixtures = 4;
  out.total += finish(dish);
  for (size_t i = 0; i < s.amoebas.size(); ++i) {
    const double particles = cellParticles(s.amoebas[i], q);
    if (particles > kBudget.maxCellParticles && out.ok) {
      out.ok = false;
      out.error = "amoebas[" + std::to_string(i) + "].cytoplasm.particleRadius: would create " + grouped(particles) +
                  " particles in one cell, more than " + grouped(kBudget.maxCellParticles);
    }
    parts.push_back({"amoebas[" + std::to_string(i) + "]", 1, amoeba(s.amoebas[i], q)});
  }
  auto group = [&](const char* kind, size_t i, double n, const Estimate& one) {
    parts.push_back({std::string(kind) + "[" + std::to_string(i) + "]", n, times(one, n)});
  };
  for (size_t i = 0; i < s.platelets.size(); ++i)
    group("platelets", i, s.platelets[i].count + double(s.platelets[i].at.size()), platelet(s.platelets[i]));
  for (size_t i = 0; i < s.agar.size(); ++i) group("agar", i, s.agar[i].count + double(s.agar[i].at.size()), agar());
  for (size_t i = 0; i < s.rigidCells.size(); ++i)
    group("rigidCells", i, s.rigidCells[i].count + double(s.rigidCells[i].at.size()), rigidCell(s.rigidCells[i]));
  for (const Contributor& c : parts) out.total += c.estimate;
  if (!out.ok) return out;

  const auto biggest = [&](double Estimate::*field) {
    return *std::max_element(parts.begin(), parts.end(),
                             [&](const Contributor& a, const Contributor& b) { return a.estimate.*field < b.estimate.*field; });
  };
  if (out.total.bytes > kBudget.maxBytes) {
    out.ok = false;
    out.error = "budget: the world would need about " + megabytes(out.total.bytes) + ", more than the " +
                megabytes(kBudget.maxBytes) + " a world may use; the biggest part is " +
                describe(biggest(&Estimate::bytes));
  } else if (out.total.work > kBudget.maxWork) {
    out.ok = false;
    out.error = "budget: one step would take about " + grouped(out.total.work / 1e6) + " ms, more than the " +
                grouped(kBudget.maxWork / 1e6) + " ms a step may take; the biggest part is " +
                describe(biggest(&Estimate::work));
  }
  return out;
}

} // namespace phago
