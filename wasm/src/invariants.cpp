#include "invariants.h"

#include <cmath>
#include <cstring>

#include "polygon.h"
#include "world.h"

namespace phago {

namespace {

constexpr float kStretchTolerance = 0.02f;
// Far above anything the scenes reach (a cell crawling, platelets pushed), far below an explosion.
constexpr float kMaxKineticEnergyPerBody = 5e4f;

bool finite(b2Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

std::string str(float f) {
  char buf[32];
  snprintf(buf, sizeof buf, "%g", double(f));
  return buf;
}

std::optional<Violation> checkState(const World& w) {
  const std::vector<uint32_t>& s = w.state();
  using layout::Section;
  namespace T = layout::table;
  if (s.size() < layout::kHeaderWords) return Violation{"state buffer", "header", "shorter than the header"};
  if (s[layout::header::kTotalWords] != s.size())
    return Violation{"state buffer", "header", "total words differ from the buffer"};
  auto entry = [&](Section k) { return &s[layout::kSectionTable + uint32_t(k) * layout::kTableEntryWords]; };
  for (uint32_t k = 0; k < layout::kSectionCount; ++k) {
    const uint32_t* e = entry(Section(k));
    if (e[T::kOffset] + uint64_t(e[T::kCount]) * e[T::kStride] > s.size())
      return Violation{"state buffer", "section " + std::to_string(k), "runs past the end"};
  }
  if (entry(Section::Amoebas)[T::kCount] != w.amoebas().size() ||
      entry(Section::SoftBodies)[T::kCount] != w.platelets().size() + w.rigidCells().size() ||
      entry(Section::Agar)[T::kCount] != w.agar().size() ||
      entry(Section::Particles)[T::kCount] != uint32_t(w.particleCount()) ||
      entry(Section::Bacteria)[T::kCount] != w.bacteria().size())
    return Violation{"state buffer", "section table", "counts differ from the world"};
  // Every position word (x, y) of the position-bearing sections is finite.
  struct Position {
    Section section;
    uint32_t x, y;
  };
  for (const Position& p : {Position{Section::Vertices, layout::vertex::kX, layout::vertex::kY},
                            Position{Section::Particles, layout::particle::kX, layout::particle::kY},
                            Position{Section::Agar, layout::agar::kX, layout::agar::kY},
                            Position{Section::Bacteria, layout::bacterium::kX, layout::bacterium::kY}}) {
    const uint32_t* e = entry(p.section);
    for (uint32_t i = 0; i < e[T::kCount]; ++i)
      for (uint32_t word : {p.x, p.y}) {
        float f;
        std::memcpy(&f, &s[e[T::kOffset] + i * e[T::kStride] + word], 4);
        if (!std::isfinite(f))
          return Violation{"finite", "state section " + std::to_string(uint32_t(p.section)), "record " + std::to_string(i)};
      }
  }
  return std::nullopt;
}

} // namespace

std::optional<Violation> checkInvariants(const World& w) {
  b2World& box = const_cast<World&>(w).box2d();
  const b2Vec2 lo = w.dish().min, hi = w.dish().max;
  const float margin = w.scene().dish.wallThickness;
  int bodies = 0;
  float energy = 0;
  for (const b2Body* b = box.GetBodyList(); b; b = b->GetNext()) {
    if (b->GetType() != b2_dynamicBody) continue;
    ++bodies;
    const b2Vec2 p = b->GetPosition(), v = b->GetLinearVelocity();
    const std::string who = "body of kind " + std::to_string(uint32_t(kindOf(b))) + " id " + std::to_string(idOf(b));
    if (!finite(p) || !finite(v) || !std::isfinite(b->GetAngle())) return Violation{"finite", who, "position or velocity"};
    if (p.x < lo.x - margin || p.y < lo.y - margin || p.x > hi.x + margin || p.y > hi.y + margin)
      return Violation{"inside the dish", who, "at (" + str(p.x) + ", " + str(p.y) + ")"};
    energy += 0.5f * b->GetMass() * v.LengthSquared();
  }
  if (energy > kMaxKineticEnergyPerBody * float(std::max(1, bodies)))
    return Violation{"bounded kinetic energy", "world", str(energy)};

  for (const auto& a : w.amoebas()) {
    const std::string who = "amoeba " + std::to_string(a->id());
    const b2ParticleSystem& ps = a->particles();
    for (int32 i = 0; i < ps.GetParticleCount(); ++i)
      if (!finite(ps.GetPositionBuffer()[i]) || !finite(ps.GetVelocityBuffer()[i]))
        return Violation{"finite", who + " particle " + std::to_string(i), "position or velocity"};
    if (a->outside() > 0) return Violation{"particle inside its cell", who, std::to_string(a->outside()) + " outside"};
    // Box2D's position slop is absolute (b2_linearSlop): an engulfed cell shrunk to `scale` keeps
    // the same absolute tolerance on its shorter links, not the same fraction of them.
    if (a->maxStretch() > a->spec().chain.maxStretch + kStretchTolerance / a->scale())
      return Violation{"link within its cap", who, "stretch " + str(a->maxStretch()) + " at scale " + str(a->scale())};
    size_t crossing[2];
    if (!isSimplePolygon(a->outline().data(), a->outline().size(), crossing))
      return Violation{"chain outline is a simple polygon", who,
                       "segments from links " + std::to_string(crossing[0]) + " and " + std::to_string(crossing[1]) + " cross"};
  }
  for (const auto& r : w.rigidCells()) {
    std::vector<b2Vec2> ring;
    for (const b2Body* b : r->outer()) ring.push_back(b->GetPosition());
    if (!pointInPolygon(ring.data(), ring.size(), r->position()))
      return Violation{"kernel inside its ring", "rigid cell " + std::to_string(r->id()),
                       "stage " + std::to_string(int(r->stage)) + " at scale " + str(r->scale())};
  }
  return checkState(w);
}

} // namespace phago
