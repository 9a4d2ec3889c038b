// The benchmark's recorded input and camera, as functions of simulated time, so every quality
// level and build (native, wasm in Node, the page) replays exactly the same session.
// Mirrored by scripts/bench/scenario.mjs; keep the two in step.
#pragma once
#include <Box2D/Box2D.h>

#include <cmath>

namespace phago::bench {

// The player's goal at time t: a slow figure of eight through the middle of the dish.
inline b2Vec2 routeGoal(b2Vec2 dishMin, b2Vec2 dishMax, double t) {
  const b2Vec2 half = 0.4f * (dishMax - dishMin);
  const float a = float(t) * 2 * b2_pi / 60; // one lap a minute
  return b2Vec2(half.x * std::cos(a), half.y * std::sin(2 * a));
}

// The page's camera: 85 world units wide at 16:10, centred on the player.
constexpr float kViewHalfWidth = 42.5f, kViewHalfHeight = 26.5f;

} // namespace phago::bench
