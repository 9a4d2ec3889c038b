// Helpers of the division and fusion tests (division_test.cpp, fusion_test.cpp): the player's
// cells, a step that checks every invariant, splitting and fusing until done, the demo with other
// division rules, and what a fair split conserves.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "invariants.h"
#include "polygon.h"
#include "test_support.h"

namespace phago::test {
// The player's cells now.
inline std::vector<const Amoeba*> playerCells(const World& w) {
  std::vector<const Amoeba*> out;
  for (const auto& a : w.amoebas())
    if (a->isPlayer()) out.push_back(a.get());
  return out;
}

inline float chainArea(const Amoeba& a) { return polygonArea(a.outline().data(), a.outline().size()); }

// Steps once with `goal` and `buttons`, checking the invariants; false (with a failure) on a violation.
inline bool stepChecked(World& w, b2Vec2 goal, uint32_t buttons, int& step) {
  w.setInput(goal, buttons);
  w.step(1);
  ++step;
  if (auto v = checkInvariants(w)) {
    ADD_FAILURE() << describe(*v) << " at step " << step;
    return false;
  }
  if (w.absorption().improperEntries() != 0) {
    ADD_FAILURE() << "improper entry at step " << step;
    return false;
  }
  return true;
}

// Presses split once (one step), then holds still; steps until the player has `cells` cells or
// `seconds` pass. Returns the simulated time it took, or a negative number.
inline double splitUntil(World& w, b2Vec2 goal, size_t cells, double seconds) {
  int step = 0;
  const double start = w.time();
  if (!stepChecked(w, goal, PHAGO_BUTTON_SPLIT, step)) return -1;
  while (w.time() - start < seconds) {
    if (playerCells(w).size() == cells) return w.time() - start;
    if (!stepChecked(w, goal, 0, step)) return -1;
  }
  return playerCells(w).size() == cells ? w.time() - start : -1;
}

// The demo's starting cell, its fuse cooldown shortened so a test can wait it out.
inline std::string demoWith(const std::string& division) {
  std::string s = readScene("demo");
  const size_t brace = s.rfind('}');
  return s.substr(0, brace) + R"(,"division":)" + division + "}";
}

struct Before {
  int32_t particles;
  float chainArea, cellArea;
};

inline Before measureBefore(const World& w) {
  const Amoeba& p = *w.player();
  return {w.particleCount(), chainArea(p), p.area()};
}

// Areas conserved within 2 %, each daughter 40-60 % of its parent, the particle count exact.
inline void expectFairSplit(const World& w, const Before& before) {
  const auto cells = playerCells(w);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(w.particleCount(), before.particles);
  const float chain = chainArea(*cells[0]) + chainArea(*cells[1]);
  EXPECT_NEAR(chain / before.chainArea, 1.0f, 0.02f) << "chain areas " << chainArea(*cells[0]) << " + " << chainArea(*cells[1]);
  EXPECT_NEAR((cells[0]->area() + cells[1]->area()) / before.cellArea, 1.0f, 0.02f);
  for (const Amoeba* c : cells) {
    EXPECT_GE(c->area() / before.cellArea, 0.4f);
    EXPECT_LE(c->area() / before.cellArea, 0.6f);
    EXPECT_GE(chainArea(*c) / chain, 0.4f);
    EXPECT_LE(chainArea(*c) / chain, 0.6f);
    EXPECT_NEAR(c->areaConstraint()->target() / chainArea(*c), 1.0f, 0.05f) << "cell " << c->id();
  }
}

// Steps until the player's cells are one again or `seconds` pass, steering all at `goal`.
inline double fuseUntil(World& w, b2Vec2 goal, double seconds) {
  int step = 0;
  const double start = w.time();
  while (w.time() - start < seconds) {
    if (playerCells(w).size() == 1) return w.time() - start;
    if (!stepChecked(w, goal, PHAGO_BUTTON_MOVE, step)) return -1;
  }
  return playerCells(w).size() == 1 ? w.time() - start : -1;
}

} // namespace phago::test
