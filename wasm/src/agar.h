// Agar (thesis 3.1.4): small single-circle bodies, the common nourishment.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "body_tag.h"
#include "scene.h"

namespace phago {

class Agar : public Absorbable {
public:
  // Creates its body in `world`; the destructor destroys it.
  Agar(b2World& world, const AgarGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 at, float radius, uint32_t id);
  ~Agar();
  Agar(const Agar&) = delete;
  Agar& operator=(const Agar&) = delete;

  float radius;                     // at full size
  float gateLeft = 0;               // seconds its collisions with the gated links stay off
  bool releasing = false;           // could not get in: being pushed back out through the gate
  std::vector<uint32_t> gated;      // serials of the owner's front links when absorption started
  uint32_t gateBorn = 0;            // the owner's links with this serial or later (born in the gate) pass it too

  uint32_t id() const { return id_; }
  b2Body* body() const { return body_; }
  b2Vec2 position() const { return body_->GetPosition(); }
  float area() const { return b2_pi * radius * radius; }
  // The distance from its centre to its edge now: how far the gate must reach (absorption.cpp).
  float reach() const { return radius * scale_; }
  float scale() const { return scale_; }
  void setScale(float s);

private:
  b2Body* body_;
  uint32_t id_;
  float scale_ = 1;
};

} // namespace phago
