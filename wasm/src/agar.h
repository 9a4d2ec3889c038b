// Agar (thesis 3.1.4): small single-circle bodies, the common nourishment.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "body_tag.h"
#include "scene.h"

namespace phago {

struct Agar : Absorbable {
  Agar(uint32_t id, b2Body* body, float radius) : body(body), radius(radius), id_(id) {}

  b2Body* body;
  float radius;                     // at full size
  float gateLeft = 0;               // seconds its collisions with the gated links stay off
  bool releasing = false;           // could not get in: being pushed back out through the gate
  std::vector<uint32_t> gated;      // serials of the owner's front links when absorption started
  uint32_t gateBorn = 0;            // the owner's links with this serial or later (born in the gate) pass it too

  uint32_t id() const { return id_; }
  b2Vec2 position() const { return body->GetPosition(); }
  float area() const { return b2_pi * radius * radius; }
  float scale() const { return scale_; }
  void setScale(float s);

private:
  uint32_t id_;
  float scale_ = 1;
};

std::unique_ptr<Agar> createAgar(b2World& world, const AgarGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 at,
                                 float radius, uint32_t id);

} // namespace phago
