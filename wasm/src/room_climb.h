// Climbing to room inside a chain: from `at`, to the best of its eight neighbours `step` apart
// while room(p) (how far p is from the chain, negative outside it) is under `need`, stopping at
// the most room near it if it never fits. What must fit inside a cell so reaches it without
// passing a waist: a prey being pulled in (engulfing.cpp), a batch of grown cytoplasm (amoeba.cpp).
#pragma once
#include <Box2D/Box2D.h>

namespace phago {

template <class Room>
b2Vec2 climbToRoom(b2Vec2 at, float need, float step, Room room) {
  float here = room(at);
  for (int k = 0; k < 256 && here < need; ++k) {
    b2Vec2 best = at;
    float most = here;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) {
        if (!i && !j) continue;
        const b2Vec2 p = at + step * b2Vec2(float(i), float(j));
        const float r = room(p);
        if (r > most) most = r, best = p;
      }
    if (best == at) break; // the most room near where it started, and it does not fit
    at = best;
    here = most;
  }
  return at;
}

} // namespace phago
