// Physical absorption and consumption (thesis 3.1.3, 3.3.1). An object that touches a cell
// moving toward it for `holdTime` is absorbed: agar passes a gate in the front links (their
// collisions with it are off for a while), a rigid cell is pulled to the centroid and shrunk while
// the cell holds still. The outcome is decided by ray casting over the chain centres; nothing is
// left half inside. Holding consume shrinks what is inside until it is destroyed, and the cell grows.
// Issue 17: amoebas engulf amoebas the way they swallow rigid cells (the player or a rival, big
// enough by the same area ratio): contact, timer, pulled in and shrunk; rivals digest on their own.
// That part is implemented in engulfing.cpp.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "events.h"
#include "population.h"
#include "scene.h"

namespace phago {

class Absorption : public b2ContactListener, public b2ContactFilter {
public:
  Absorption(const AbsorptionSpec& rules, float timeStep) : rules_(rules), dt_(timeStep) {}
  void setTimeStep(float timeStep) { dt_ = timeStep; }

  // Before the physics step: pull rigid cells being swallowed toward their cell's centroid.
  void beforeStep(Population& pop);
  // After it: contacts and timers, outcomes, consumption for the player's cells while the consume
  // button is held, improper entries. May destroy consumed objects.
  void afterStep(Population& pop, bool playerConsumes, b2World& world, EventList& events);

  // The rules of thesis 3.3.1: big enough by area ratio, and no other rigid cell inside.
  bool canAbsorb(const Population& pop, const Amoeba& cell, const RigidCell& rigid) const;
  // Issue 17: `cell` could engulf `prey` now (both the player or rivals, the area ratio, both free).
  bool canEngulf(const Population& pop, const Amoeba& cell, const Amoeba& prey) const;
  // The area rule alone (the markers: it could eat, once it is free to).
  bool bigEnough(const Amoeba& cell, const Amoeba& prey) const { return cell.area() >= rules_.ratio * prey.area(); }
  // The amoeba `cell` is pulling in now, 0 if none.
  uint32_t engulfing(const Amoeba& cell) const;
  bool consuming(const Amoeba& cell) const;
  uint32_t improperEntries() const { return improper_; }
  // The cytoplasm area a cell gains by digesting an object of `kind` and `area`.
  float growthFor(ObjectKind kind, float area) const {
    return rules_.growth * (kind == ObjectKind::Agar ? rules_.agarYield : 1.0f) * area;
  }

  // The gate: contacts between a cell's links and an object it is absorbing are disabled.
  void PreSolve(b2Contact* contact, const b2Manifold* oldManifold) override;
  // The particles of an engulfed amoeba pass through the links of the cell engulfing it.
  using b2ContactFilter::ShouldCollide;
  bool ShouldCollide(b2Fixture* fixture, b2ParticleSystem* particles, int32 index) override;

private:
  struct Candidate {
    uint32_t cell, object;
    Kind kind;
    float held;
    bool seen;
  };
  struct Swallow {
    uint32_t cell, rigid;
    float elapsed, targetScale;
  };

  struct Engulf {
    uint32_t cell, prey;
    float elapsed, fromScale, toScale;
  };
  // Room a failed engulfing gives back to its cell, a share a step.
  struct Release {
    uint32_t cell;
    float room, left;
  };

  void findCandidates(Population& pop, EventList& events);
  void start(Population& pop, Amoeba& cell, const Candidate& c, EventList& events);
  // Engulfing (engulfing.cpp): an amoeba taking in a whole amoeba.
  void startEngulf(Population& pop, Amoeba& cell, uint32_t prey, EventList& events);
  void pullEngulfed(Population& pop);
  void settleEngulf(Population& pop, EventList& events);
  void consumeAmoebas(Population& pop, bool playerConsumes, EventList& events);
  void digest(Population& pop, Amoeba& cell, Amoeba& prey, EventList& events);
  // Which amoebas' particles the contact filter sees: the engulfed and those holding one.
  void updateFilters(Population& pop);
  // Rivals digest whatever they hold, the player's cells while consume is held; an engulfed cell nothing.
  static bool digests(const Amoeba& cell, bool playerConsumes) {
    return ((playerConsumes && cell.isPlayer()) || cell.isRival()) && cell.stage == Stage::Free;
  }
  void settleAgar(Population& pop, EventList& events); // agar and bacteria: the gate
  template <typename Pellet>
  void settleGate(Population& pop, Pellet& a, ObjectKind kind, EventList& events);
  void settleRigid(Population& pop, EventList& events);
  void consume(Population& pop, bool playerConsumes, EventList& events);
  void checkImproper(Population& pop, b2World& world, EventList& events);
  bool gated(b2Body* link, b2Body* other) const;
  // `held` is inside an amoeba that `cell` is taking in (or inside one inside it) and still passing its chain.
  bool carriedIn(uint32_t cell, const Absorbable& held) const;

  AbsorptionSpec rules_;
  float dt_;
  Population* pop_ = nullptr; // for the contact callback, set during a step
  std::vector<Candidate> candidates_;
  std::vector<Swallow> swallows_;
  std::vector<Engulf> engulfs_;
  std::vector<Release> releases_;
  std::vector<uint32_t> consumingCells_;
  uint32_t improper_ = 0;
};

} // namespace phago
