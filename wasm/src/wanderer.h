// The trivial random AI of thesis 3.3.1: every cell the player does not control heads for a
// seeded random point in the dish and picks a new one every few seconds or on arrival.
#pragma once
#include <Box2D/Box2D.h>

#include "rng.h"

namespace phago {

class Wanderer {
public:
  Wanderer(uint64_t seed, b2Vec2 min, b2Vec2 max) : rng_(seed), min_(min), max_(max) {}

  b2Vec2 goal(b2Vec2 at, float dt) {
    timer_ -= dt;
    if (timer_ <= 0 || (goal_ - at).LengthSquared() < 4) {
      const b2Vec2 margin = 0.1f * (max_ - min_);
      const float x = rng_.uniform(min_.x + margin.x, max_.x - margin.x); // x first on every compiler
      goal_.Set(x, rng_.uniform(min_.y + margin.y, max_.y - margin.y));
      timer_ = rng_.uniform(3, 8);
    }
    return goal_;
  }

private:
  Rng rng_;
  b2Vec2 min_, max_;
  b2Vec2 goal_{0, 0};
  float timer_ = 0;
};

} // namespace phago
