// The greedy scripted player of issue 11: it always steers a little past the nearest free agar
// and holds consume whenever something is inside. Shared by the stress test and the bench.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>

#include "phago.h"
#include "scenario.h"
#include "world.h"

namespace phago::bench {

// How far past the pellet the goal is set, so the front keeps pressing through it.
constexpr float kGreedyOvershoot = 1;

// Sets the input and camera of one greedy step (call before World::step).
inline void greedyInput(World& w, float overshoot = kGreedyOvershoot) {
  const Amoeba& cell = *w.player();
  const b2Vec2 c = cell.centroid();
  const Agar* nearest = nullptr;
  float best = b2_maxFloat;
  bool inside = false;
  for (const auto& a : w.agar()) {
    if (a->owner == cell.id() && a->stage >= Stage::Absorbed) inside = true;
    if (a->stage != Stage::Free) continue;
    const float d = (a->position() - c).LengthSquared();
    if (d < best) best = d, nearest = a.get();
  }
  for (const auto& r : w.rigidCells()) inside = inside || (r->owner == cell.id() && r->stage >= Stage::Absorbed);
  b2Vec2 goal = c;
  if (nearest) {
    b2Vec2 dir = nearest->position() - c;
    dir.Normalize();
    goal = nearest->position() + overshoot * dir;
  }
  w.setInput(goal, (nearest ? PHAGO_BUTTON_MOVE : 0u) | (inside ? PHAGO_BUTTON_CONSUME : 0u));
  w.setView(c, b2Vec2(kViewHalfWidth, kViewHalfHeight));
}

} // namespace phago::bench
