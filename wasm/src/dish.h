// The dish: four static walls whose inner faces bound the simulation.
#pragma once
#include <Box2D/Box2D.h>

#include "scene.h"

namespace phago {

struct Dish {
  b2Body* walls;
  b2Vec2 min, max; // inner faces
};

// The inner faces only (walls null), for placing objects before the walls are built.
Dish dishBounds(const DishSpec& spec);
Dish createDish(b2World& world, const DishSpec& spec);

} // namespace phago
