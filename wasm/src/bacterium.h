// A bacterium (issue 17): a small rod of fused circles on one body that swims by run and tumble.
// On a run it is pushed along its axis against the fluid's drag; a tumble turns it in place by a
// seeded angle. With an attractant to sense it compares the concentration at its head with what
// it remembers of the last second, and tumbles less while it rises (bacteria sense over time, not
// across their length). A cell absorbs and consumes it as it does agar (absorption.cpp); inside,
// it wriggles on at a fraction of its speed until digested.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "body_tag.h"
#include "chemical_field.h"
#include "rng.h"
#include "scene.h"

namespace phago {

class Bacterium : public Absorbable {
public:
  // Creates its body in `world` at `at`, its axis at `angle`; the destructor destroys it.
  Bacterium(b2World& world, const BacteriaGroupSpec& spec, int group, const PhysicsSpec& physics, b2Vec2 at,
            float angle, uint32_t id, uint64_t seed);
  ~Bacterium();
  Bacterium(const Bacterium&) = delete;
  Bacterium& operator=(const Bacterium&) = delete;

  // The agar gate's state (absorption.cpp), as Agar has it.
  float gateLeft = 0;
  bool releasing = false;
  std::vector<uint32_t> gated;
  uint32_t gateBorn = 0;

  // Before the physics step: the run's thrust or the tumble's turn. `field` may be null.
  void swim(float dt, const ChemicalField* field);
  // Counts the division timer down; true once it has run out (it stays out until restart()).
  bool dueToDivide(float dt);
  // A new division interval, drawn from the bacterium's own seeded generator.
  void restartDivision();

  uint32_t id() const { return id_; }
  int group() const { return group_; }
  const BacteriaGroupSpec& spec() const { return spec_; }
  b2Body* body() const { return body_; }
  b2Vec2 position() const { return body_->GetPosition(); }
  float angle() const { return body_->GetAngle(); }
  b2Vec2 axis() const { return body_->GetWorldVector(b2Vec2(1, 0)); }
  bool tumbling() const { return tumbleLeft_ > 0; }
  // The distance from its centre to its tip at its current scale: how far the gate must reach.
  float reach() const { return 0.5f * spec_.length * scale_; }
  // Full-size area of the rod (a stadium).
  float area() const;
  float scale() const { return scale_; }
  // Shrinks every circle about the centre, keeping the mass (as Agar::setScale, for the same reason).
  void setScale(float s);
  // A seed for a daughter's generator, drawn from this one's.
  uint64_t daughterSeed() { return rng_.next64(); }

private:
  const BacteriaGroupSpec& spec_;
  int group_;
  b2Body* body_;
  uint32_t id_;
  Rng rng_;
  float damping_;
  float scale_ = 1;
  float tumbleLeft_ = 0, turnRate_ = 0;
  float divisionLeft_ = 0;
  float remembered_ = -1; // the concentration it compares with; negative until first sensed
};

} // namespace phago
