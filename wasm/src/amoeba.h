// The amoeboid cell (thesis 3.1.2, filled chain model): a closed chain of small circle bodies
// joined by distance joints and capped by rope joints, filled with LiquidFun water particles in
// a particle system of its own. Each step the chain is partitioned into front, rear and wings.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "cell_area.h"
#include "events.h"
#include "rng.h"
#include "scene.h"

namespace phago {

enum class Part : uint8_t { Front, Rear, Wing };

class Amoeba {
public:
  Amoeba(b2World& world, const AmoebaSpec& spec, const PhysicsSpec& physics, uint32_t id, Rng& rng);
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
  // A quality change in place: the chain is resampled along its current outline at the new link
  // spacing, and the cytoplasm keeps its area with particles of the new radius (fewer or more,
  // placed where the old ones were, keeping their tints). Call between steps.
  void reparameterize(float linkSpacing, float particleRadius);
  // After the physics step: outline, centroid, link stretch and particles outside the chain.
  void measure(EventList& events);

  uint32_t id() const { return id_; }
  bool isPlayer() const { return spec_.player; }
  const AmoebaSpec& spec() const { return spec_; }
  const std::vector<b2Body*>& links() const { return links_; }
  const std::vector<Part>& parts() const { return parts_; }
  const std::vector<b2Vec2>& outline() const { return outline_; } // chain centres, CCW
  b2Vec2 centroid() const { return centroid_; }
  b2Vec2 goal() const { return goal_; }
  bool moving() const { return moving_; }
  float restLength() const { return restLength_; }
  float maxStretch() const { return maxStretch_; } // largest link length / rest length
  uint32_t outside() const { return uint32_t(outsideIds_.size()); }
  // Thesis 3.3.1: the cell's area is the sum of its particles' areas.
  float area() const;
  // The chain's area constraint (cell_area.h); null when the spec does not hold the area.
  const CellArea* areaConstraint() const { return area_.get(); }
  b2ParticleSystem& particles() const { return *particles_; }
  int32_t particleCount() const { return particles_->GetParticleCount(); }
  int32_t initialParticles() const { return initialParticles_; }
  // While it swallows a rigid cell the amoeba ignores input (thesis 3.1.3).
  bool frozen = false;
  uint32_t consumedAgar = 0, consumedRigid = 0;
  float consumedArea = 0;

private:
  void buildChain();
  void fill(Rng& rng);
  void partition(b2Vec2 goal);
  void updateOutline();
  void insertLink();
  b2Body* createLink(b2Vec2 at);
  void joinLinks(b2Body* a, b2Body* b);
  b2Vec2 spawnPoint();

  AmoebaSpec spec_;
  uint32_t id_;
  b2World& world_;
  Rng rng_;
  float timeStep_, linearDamping_;
  int initialLinks_ = 0, initialParticles_ = 0, pendingParticles_ = 0;
  uint32_t nextParticleId_ = 0;
  b2ParticleSystem* particles_ = nullptr;
  std::unique_ptr<CellArea> area_;
  std::vector<b2Body*> links_;
  std::vector<Part> parts_;
  std::vector<b2Vec2> outline_;
  std::vector<uint32_t> outsideIds_; // particle ids (user data) outside the chain, sorted
  b2Vec2 centroid_{0, 0};
  b2Vec2 goal_{0, 0};
  bool moving_ = false;
  float restLength_ = 0;
  float maxStretch_ = 1;
};

// A particle's drawn radius factor, derived from its id so it never changes.
float particleSizeFactor(uint32_t particleId);

} // namespace phago
