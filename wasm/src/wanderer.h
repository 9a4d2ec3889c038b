// The trivial random AI of thesis 3.3.1: every cell the player does not control heads for a
// seeded random point in the dish and picks a new one every few seconds or on arrival.
#pragma once
#include <Box2D/Box2D.h>

#include "rng.h"
#include "scene.h"

namespace phago {

class Wanderer {
public:
  Wanderer(uint64_t seed, b2Vec2 min, b2Vec2 max, const WanderSpec& spec = WanderSpec{})
      : rng_(seed), min_(min), max_(max), spec_(spec) {}

  b2Vec2 goal(b2Vec2 at, float dt) {
    timer_ -= dt;
    if (timer_ <= 0 || (goal_ - at).LengthSquared() < spec_.arrival * spec_.arrival) {
      const b2Vec2 margin = 0.1f * (max_ - min_);
      const float x = rng_.uniform(min_.x + margin.x, max_.x - margin.x); // x first on every compiler
      goal_.Set(x, rng_.uniform(min_.y + margin.y, max_.y - margin.y));
      timer_ = rng_.uniform(spec_.interval.min, spec_.interval.max);
    }
    return goal_;
  }

private:
  Rng rng_;
  b2Vec2 min_, max_;
  WanderSpec spec_;
  b2Vec2 goal_{0, 0};
  float timer_ = 0;
};

} // namespace phago
