// Fusion of the player's cells (issue 16) on the real core: two of its cells that touch after the
// cooldown join again and the joined chain sheds its second membrane. Every step keeps all
// invariants (invariants.h) and no improper entry.
#include <cmath>
#include <cstdio>

#include "division_support.h"

using namespace phago;
using namespace phago::test;

TEST(Division, SisterCellsThatTouchAfterTheCooldownFuseBack) {
  auto w = makeWorld(demoWith(R"({"fuseAfter":3})"));
  const b2Vec2 aside = w->player()->centroid() + b2Vec2(30, 0);
  const Before before = measureBefore(*w);
  ASSERT_GT(splitUntil(*w, aside, 2, 2.0), 0);
  const double divided = w->time();
  // Steered at one point, the daughters crowd together and touch; none fuses before the cooldown.
  const b2Vec2 goal = w->player()->centroid() + b2Vec2(0, 25);
  const double took = fuseUntil(*w, goal, 12);
  ASSERT_GT(took, 0) << "no fusion";
  EXPECT_GE(w->time() - divided, 3.0);
  EXPECT_EQ(w->particleCount(), before.particles);
  int step = 0;
  for (int i = 0; i < 90; ++i) ASSERT_TRUE(stepChecked(*w, goal, 0, step));
  EXPECT_NEAR(chainArea(*w->player()) / before.chainArea, 1.0f, 0.02f);
  EXPECT_NEAR(w->player()->area() / before.cellArea, 1.0f, 0.02f);
}

TEST(Division, FusionJoinsWithin2sOfTouching) {
  auto w = makeWorld(demoWith(R"({"fuseAfter":0})"));
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(30, 0), 2, 2.0), 0);
  // With no cooldown the sisters, still touching at the seam, start fusing at once.
  int step = 0;
  const double start = w->time();
  while (playerCells(*w).size() == 2 && w->time() - start < 2.0)
    ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  EXPECT_EQ(playerCells(*w).size(), 1u) << "still two cells after 2 s";
}

namespace {

// The chain's length over `reserve` times the circumference of a circle of its area: the same for a cell
// whose membrane is what the growth law gives its cytoplasm (the starting cell's), about sqrt 2
// for a chain that holds two cells' membranes.
float membraneRatio(const Amoeba& a) {
  const auto& o = a.outline();
  float perimeter = 0;
  for (size_t k = 0; k < o.size(); ++k) perimeter += (o[(k + 1) % o.size()] - o[k]).Length();
  return perimeter / (a.spec().chain.reserve * 2 * std::sqrt(b2_pi * chainArea(a)));
}

} // namespace

TEST(Division, AFusedCellShedsTheSecondMembraneToWithin5PercentOfOneCells) {
  auto w = makeWorld(demoWith(R"({"fuseAfter":0})"));
  const Before before = measureBefore(*w);
  const float parent = membraneRatio(*w->player());
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(30, 0), 2, 2.0), 0);
  ASSERT_GT(fuseUntil(*w, w->player()->centroid(), 2.0), 0);
  const float fused = membraneRatio(*w->player());
  const size_t fusedLinks = w->player()->links().size();
  int step = 0;
  for (int i = 0; i < 240; ++i) ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  const float settled = membraneRatio(*w->player());
  std::printf("membrane / (reserve x circumference of the area): parent %.3f, fused %.3f (%zu links), 4 s later %.3f (%zu links)\n",
              parent, fused, fusedLinks, settled, w->player()->links().size());
  // Against the parent's own ratio: the cortex draws a free cell's outline in below its membrane's
  // rest length (docs/scenes.md), so a single cell's ratio is under 1.
  EXPECT_GT(fused / parent, 1.25f) << "the joined chain holds both membranes";
  EXPECT_NEAR(settled / parent, 1.0f, 0.05f);
  EXPECT_LT(w->player()->links().size(), fusedLinks * 4 / 5) << "the surplus links were shed";
  EXPECT_EQ(w->particleCount(), before.particles);
  EXPECT_EQ(w->particlesOutside(), 0u);
  EXPECT_NEAR(chainArea(*w->player()) / before.chainArea, 1.0f, 0.02f);
}
