// Agar (thesis 3.1.4): small single-circle bodies, the common nourishment.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>

#include "scene.h"

namespace phago {

struct Agar {
  uint32_t id;
  b2Body* body;
  float radius;
};

Agar createAgar(b2World& world, const AgarGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 at, float radius,
                uint32_t id);

} // namespace phago
