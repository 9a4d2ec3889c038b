// The demo scene's player crawling through the platelet field: the leak and stretch invariants.
#include <cmath>

#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

// Steers the player along a route through the dense middle of the dish and back.
b2Vec2 routeGoal(const World& w, int step, int steps) {
  const b2Vec2 half = 0.4f * (w.dish().max - w.dish().min);
  const float t = float(step) / float(steps) * 4 * b2_pi;
  return b2Vec2(half.x * std::cos(t), half.y * std::sin(2 * t));
}

} // namespace

TEST(Crawl, NoParticleLeavesTheChainOverTwoMinutesThroughPlatelets) {
  auto world = makeWorld(readScene("demo"), 7);
  ASSERT_TRUE(world->player());
  const int steps = int(120 / world->scene().physics.timeStep);
  const float cap = world->player()->spec().chain.maxStretch;
  const b2Vec2 start = world->player()->centroid();
  float farthest = 0;
  int platesTouched = 0;
  for (int i = 0; i < steps; ++i) {
    world->setInput(routeGoal(*world, i, steps), PHAGO_BUTTON_MOVE);
    world->step(1);
    ASSERT_EQ(world->particlesOutside(), 0u) << "step " << i;
    ASSERT_LE(world->player()->maxStretch(), cap + 0.02f) << "step " << i;
    farthest = std::fmax(farthest, (world->player()->centroid() - start).Length());
    if (i % 60 == 0) {
      for (const auto& p : world->platelets())
        platesTouched += (p->kernel()->GetPosition() - p->anchor()).Length() > 0.3f;
    }
  }
  EXPECT_GT(farthest, 40) << "the route must actually cross the dish";
  EXPECT_GT(platesTouched, 0) << "the crawl must push platelets aside";
}
