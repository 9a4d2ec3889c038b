// The amoeboid cell (thesis 3.1.2, filled chain model): a closed chain of small circle bodies
// joined by distance joints and capped by rope joints, filled with LiquidFun water particles in
// a particle system of its own. Each step the chain is partitioned into front, rear and wings.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "body_tag.h"
#include "cell_area.h"
#include "events.h"
#include "polygon.h"
#include "rng.h"
#include "scene.h"

namespace phago {

enum class Part : uint8_t { Front, Rear, Wing };

// One counter per world hands out particle ids in creation order: unique across all the world's
// cells (the owner is not packed into the id) and deterministic.
struct ParticleIds {
  uint32_t next = 0;
};

// What the core knows of one particle beyond LiquidFun's buffers: its id and the growth it came
// from (0 the initial fill, n the growth after the cell's n-th meal).
struct ParticleTag {
  uint32_t id;
  uint32_t generation;
};

// An amoeba is itself absorbable (issue 17): a rival or the player can be engulfed by a bigger cell.
class Amoeba : public Absorbable {
public:
  Amoeba(b2World& world, const AmoebaSpec& spec, const PhysicsSpec& physics, uint32_t id, Rng& rng,
         ParticleIds& particleIds);
  ~Amoeba();
  Amoeba(const Amoeba&) = delete;
  Amoeba& operator=(const Amoeba&) = delete;

  // Before the physics step: partition the chain and set the crawl velocities, at
  // `speedFactor` of the cell's speed (consumption slows it).
  void drive(b2Vec2 goal, bool moving, float speedFactor = 1);
  // Thesis 3.1.2 dynamic scalability: queues particles worth `area` of new cytoplasm; they are
  // added a few per step at the centroid, and chain links are inserted to keep the chain's
  // length in proportion. Call between steps.
  void grow(float area);
  void applyGrowth();
  bool growing() const { return pendingParticles_ > 0; }
  // A quality change in place, with the link spacing and particle radius as multiples of the
  // spec's. The targets come from the cell's canonical size (its cytoplasm counted in particles
  // of the spec's radius, and the chain that goes with it), never from the current counts, so any
  // sequence of changes ends where one change to the last level does: the chain is resampled
  // along its outline to the target link count and rest length, and the cytoplasm is rebuilt
  // with the target count of particles of the new radius (placed where the old ones were,
  // keeping their tints). Call between steps.
  void reparameterize(float linkScale, float particleScale);
  // What reparameterize(linkScale, particleScale) would build.
  int linkTarget(float linkScale) const;
  int32_t particleTarget(float particleScale) const;
  // After the physics step: outline, centroid, link stretch and particles outside the chain.
  void measure(EventList& events);

  // Division and fusion (division.h decides when), chain surgery between steps (cell_surgery.cpp).
  // Nothing is created or destroyed: links, particles and the area target are handed over.
  // Cuts the chain at links i and j: this cell keeps the loop i..j (closed by a joint j-i), the
  // daughter (a new cell, id `id`) the loop j+1..i-1 (closed by a joint i-1 - j+1). Every
  // particle goes to the loop that holds it, the cytoplasm and area target by particle share.
  std::unique_ptr<Amoeba> divide(size_t i, size_t j, uint32_t id);
  // While the furrow between links i and j closes, each lobe holds the area it has now
  // (CellArea::pinch); unpinch() holds the whole cell's again (the furrow let go, or a quality
  // change about to rebuild the chain).
  void pinch(size_t i, size_t j);
  void unpinch();
  // Takes `other`'s chain and cytoplasm into this cell: this chain opens between links a and
  // a + 1, the other's between b - 1 and b, and the two join (a - b, b - 1 - a + 1) into one loop.
  // `other` is left empty, to be removed.
  void fuse(Amoeba& other, size_t a, size_t b);
  // One more link between links at and at + 1, if the place is clear of other objects; `unfold`:
  // born on the chord, the gap's rope kept and let out (unfoldMembrane).
  bool insertLinkAt(size_t at, bool unfold = false);
  // The links the growth law gives a cell with `share` of this one's cytoplasm.
  int linkTargetForShare(double share) const;
  // The chain's rest length as a multiple of the growth law's, kept through quality changes: a
  // dividing cell grows the membrane of its two daughters (sqrt 2 for halves) before it is cut.
  void setMembrane(double m) { membrane_ = m; }
  // A fused chain holds both cells' membranes (sqrt 2 times the growth law's for two halves):
  // division.h draws every link's rest length in toward slimRestLength() (the growth law's
  // perimeter at membrane 1 over the links there are now), then settleMembrane() resamples the
  // chain along its outline to the growth law's link count, at the same rest spacing.
  float slimRestLength() const;
  void setRestLength(float rest); // every link's joint and rope cap, at once
  void settleMembrane();
  // One link more if the chain is shorter than the growth law gives (and a gap is clear).
  void growMembrane() {
    if (int(links_.size()) < linkTarget(linkScale_)) insertLink();
  }
  // A cell pressed less round than its membrane allows (its outline longer than its ropes, a
  // link halfway past its rope to its cap) draws on membrane as a cell under tension does: one
  // link more at its widest clear gap. Else the area joint, on all links at once, overpowers the
  // ropes, each on two, and the free links creep past their caps (survival soak, low: a rival
  // pressed by the wall, red cells and another rival to roundness 0.56). The link is born on the
  // chord and the gap's old rope, which carries the chain's tension, is let out to two rest
  // lengths over kUnfoldTime before it goes: cut at once, the tension it held yanked the
  // neighbours apart and the new link's fresh ropes past their caps (greedy feeding, low: 1.19).
  // At most one link more a step. `canDraw`: the cell may draw a link now (free, not remodelling);
  // unfoldings under way go on either way. Call between steps.
  void unfoldMembrane(bool canDraw, float dt);
  static constexpr float kUnfoldTime = 0.5f; // seconds to let one rest length of membrane out
  // While its chain is being cut or joined the cell holds still.
  bool remodelling = false;
  // Simulated time of the cell's last division (either side of it), or -inf: fusion waits after it.
  double dividedAt = -1e30;
  // Engulfment (issue 17): the whole cell scaled about its centroid, as a rigid cell is shrunk:
  // link and particle positions, link radius, rest length, rope caps, particle radius, area target.
  void setScale(float scale);
  float scale() const { return scale_; }
  float linkRadius() const { return spec_.chain.linkRadius * scale_; }
  // While it is engulfed its particles pass through the engulfing cell's links (the world's
  // contact filter decides), so they are never caught outside its own chain.
  void setParticleFilter(bool on);
  // Moves the whole cell (links and cytoplasm) at velocity `v`: the engulfing pull.
  void pull(b2Vec2 v);
  // The room an engulfed amoeba takes inside this cell, added to the area it holds: without it the
  // area constraint pulls the chain in behind the amoeba entering, and it never gets inside. The
  // membrane grows with the room (a link a call) as with cytoplasm: without it a chain with little
  // reserve stretches past its caps around a big prey (survival soak).
  void holdInside(float area);
  float heldByOwner = 0; // as an engulfed amoeba: the room its owner holds for it
  // As an engulfed amoeba: where it rides inside its owner (engulfing.cpp), the owner's centroid
  // unless division.cpp set it this step: while the owner divides, the centre of the daughter-to-be
  // it is in, out of the furrow, which would close through it and press its cytoplasm out.
  std::optional<b2Vec2> rideToward;
  // As an engulfed amoeba: taken in when its pull timed out with its centre inside but part of it
  // still across its owner's chain (engulfing.cpp). The two chains pass each other, as while it
  // was pulled in, until it is clear: held against the chain it crossed, it was shrunk with its
  // links pinned there and they were forced past their caps (survival soak, low).
  bool crossing = false;

  uint32_t id() const { return id_; }
  bool isPlayer() const { return spec_.player; }
  bool isRival() const { return spec_.rival; }
  const AmoebaSpec& spec() const { return spec_; }
  const std::vector<b2Body*>& links() const { return links_; }
  const std::vector<Part>& parts() const { return parts_; }
  const std::vector<b2Vec2>& outline() const { return outline_; } // chain centres, CCW
  // Every link gets a serial at creation (kept in its fixture's user data), increasing, never
  // reused: absorption tells the links present when a gate opened from those born since.
  static uint32_t linkSerial(const b2Body* link);
  uint32_t nextLinkSerial() const { return nextLinkSerial_; }
  b2Vec2 centroid() const { return centroid_; }
  b2Vec2 goal() const { return goal_; }
  bool moving() const { return moving_; }
  float restLength() const { return restLength_; }
  // The cortex springs' length: the circle's spacing, the membrane's rest length without its reserve.
  float cortexLength() const { return restLength_ / spec_.chain.reserve; }
  float maxStretch() const { return maxStretch_; } // largest link length / rest length
  uint32_t outside() const { return uint32_t(outsideIds_.size()); }
  // Thesis 3.3.1: the cell's area is the sum of its particles' areas.
  float area() const;
  // The chain's area constraint (cell_area.h); null when the spec does not hold the area.
  const CellArea* areaConstraint() const { return area_.get(); }
  // The area of the objects it holds inside, this step (CellArea::setInclusions).
  void holdInclusions(float area) {
    if (area_) area_->setInclusions(area);
  }
  b2ParticleSystem& particles() const { return *particles_; }
  int32_t particleCount() const { return particles_->GetParticleCount(); }
  int32_t initialParticles() const { return particleTarget0(initialParticles_); } // at the current quality
  // Particle i of LiquidFun's buffers (which it reorders; the tag travels with the particle).
  const ParticleTag& particleTag(int32_t i) const;
  // While it swallows a rigid cell the amoeba ignores input (thesis 3.1.3).
  bool frozen = false;
  uint32_t consumedAgar = 0, consumedRigid = 0;
  float consumedArea = 0;

private:
  void buildChain();
  void rebuildChain(int links, float restLength);
  void rebuildParticles(float radius, int32_t target);
  b2ParticleSystem* createParticles(float radius) const; // an empty system for this cell's cytoplasm
  b2ParticleDef particleDef(int32 i) const;              // particle i as it is, to create it again
  int32_t particleTarget0(double base) const;
  // The growth law's chain length for the held room as well: sqrt of the area with it over without it.
  double heldRoomFactor() const;
  void fill(Rng& rng);
  void partition(b2Vec2 goal);
  void updateOutline();
  void insertLink(bool unfold = false);
  void settleUnfolding(); // the unfolding ropes go now (before chain surgery or a new rest length)
  void unjoin(b2Body* a, b2Body* b);
  void adopt(b2Body* link); // a link handed over from another cell
  // Moves the particles for which `give(i)` holds into `to`'s system (tags and all), keeping the rest.
  template <typename Give>
  int32_t handOver(Amoeba& to, Give give);
  void* adoptTag(const ParticleTag& tag); // a slot for a particle that keeps its tag
  Amoeba(Amoeba& parent, uint32_t id); // an empty daughter: the parent's rules, no links or particles
  b2Vec2 insertionPoint(size_t at) const; // where a link between links at and at + 1 is born
  bool clearForLink(b2Vec2 at) const;
  bool foldsFree(size_t at, b2Vec2 born) const; // the chain stays a simple loop with a link born there
  b2Body* createLink(b2Vec2 at);
  void joinLinks(b2Body* a, b2Body* b);
  // How far a point is from the chain's membrane (its links' centres joined, less a link's
  // radius), negative outside the outline; where grown particles are born (spawnPoint).
  float roomAt(b2Vec2 p) const;
  b2Vec2 spawnPoint() const;
  // A tag slot for a new particle (its LiquidFun user data), reusing freed slots.
  void* newTag(uint32_t generation);

  AmoebaSpec spec_;
  uint32_t id_;
  b2World& world_;
  Rng rng_;
  float timeStep_, linearDamping_;
  // Canonical size, at the spec's link spacing and particle radius: the chain as built, and the
  // cytoplasm in particles of the spec's radius (grown by consumption).
  int initialLinks_ = 0, initialParticles_ = 0, pendingParticles_ = 0;
  float initialRestLength_ = 0;
  double cytoplasm_ = 0;
  double membrane_ = 1;
  float held_ = 0; // the room held for engulfed amoebas, in the area target's units
  float linkScale_ = 1, particleScale_ = 1, scale_ = 1;
  uint32 particleFlags_ = 0; // added to every particle's flags (the engulfed cell's filter)
  ParticleIds& particleIds_;
  std::vector<ParticleTag> tags_; // by slot; a particle's user data is its slot
  std::vector<uint32_t> freeTags_;
  uint32_t meals_ = 0; // grow() calls so far: the generation of particles added now
  uint32_t nextLinkSerial_ = 0;
  b2ParticleSystem* particles_ = nullptr;
  std::unique_ptr<CellArea> area_;
  std::vector<b2Body*> links_;
  std::vector<Part> parts_;
  std::vector<b2Vec2> outline_;
  PolygonBands bands_; // the outline's edges by height, for the leak test of every particle (measure)
  std::vector<uint32_t> outsideIds_; // particle ids (user data) outside the chain, sorted
  b2Vec2 centroid_{0, 0};
  b2Vec2 goal_{0, 0};
  bool moving_ = false;
  float restLength_ = 0;
  float maxStretch_ = 1;
  bool taut_ = false; // the outline, measured, longer than its ropes
  std::vector<b2RopeJoint*> unfolding_; // ropes across the gaps links are unfolding into (unfoldMembrane)
};

// A particle's drawn radius factor, derived from its id so it never changes.
float particleSizeFactor(uint32_t particleId);

} // namespace phago
