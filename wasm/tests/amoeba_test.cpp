#include <cmath>
#include <map>
#include <set>

#include "polygon.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

TEST(Amoeba, ChainIsClosedByOneDistanceAndOneRopeJointPerLink) {
  auto world = makeWorld(lonePlayerScene());
  const Amoeba& a = *world->player();
  const size_t n = a.links().size();
  ASSERT_GE(n, 8u);
  for (size_t i = 0; i < n; ++i) {
    b2Body* self = a.links()[i];
    b2Body* next = a.links()[(i + 1) % n];
    int distance = 0, rope = 0;
    for (b2JointEdge* e = self->GetJointList(); e; e = e->next) {
      if (e->other != next) continue;
      distance += e->joint->GetType() == e_distanceJoint;
      rope += e->joint->GetType() == e_ropeJoint;
    }
    EXPECT_EQ(distance, 1) << "link " << i;
    EXPECT_EQ(rope, 1) << "link " << i;
  }
  // Neighbouring circles overlap, so no gap exists for a particle centre to pass.
  EXPECT_LT(a.restLength(), 2 * a.spec().chain.linkRadius);
  EXPECT_GT(polygonArea(a.outline().data(), n), 0) << "outline must be counter-clockwise";
}

TEST(Amoeba, StartsFilledWithParticlesAllInside) {
  auto world = makeWorld(lonePlayerScene());
  const Amoeba& a = *world->player();
  EXPECT_GT(a.particleCount(), 300);
  EXPECT_EQ(a.outside(), 0u);
  const float r = a.spec().cytoplasm.particleRadius;
  EXPECT_FLOAT_EQ(a.area(), a.particleCount() * b2_pi * r * r);
}

TEST(Amoeba, FrontFacesTheGoalAndRearIsOpposite) {
  auto world = makeWorld(lonePlayerScene());
  world->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE);
  world->step(1);
  const Amoeba& a = *world->player();
  const size_t n = a.links().size();
  b2Vec2 front(0, 0), rear(0, 0);
  int nf = 0, nr = 0;
  for (size_t i = 0; i < n; ++i) {
    if (a.parts()[i] == Part::Front) front += a.links()[i]->GetPosition(), ++nf;
    if (a.parts()[i] == Part::Rear) rear += a.links()[i]->GetPosition(), ++nr;
  }
  ASSERT_GT(nf, 0);
  ASSERT_GT(nr, 0);
  EXPECT_NEAR(float(nf) / n, a.spec().partition.front, 0.08);
  EXPECT_GT(front.x / nf, 6) << "front centre lies toward +x";
  EXPECT_LT(rear.x / nr, -6) << "rear centre lies toward -x";
  // The partition follows the goal each step.
  world->setInput(b2Vec2(0, 40), PHAGO_BUTTON_MOVE);
  world->step(1);
  front.SetZero();
  nf = 0;
  for (size_t i = 0; i < n; ++i)
    if (a.parts()[i] == Part::Front) front += a.links()[i]->GetPosition(), ++nf;
  EXPECT_GT(front.y / nf, 6);
}

TEST(Amoeba, CrawlsTowardTheGoalAtAConstantSpeedWhateverItsDistance) {
  float travelled[2];
  const float goals[2] = {20, 2000};
  for (int k = 0; k < 2; ++k) {
    auto world = makeWorld(lonePlayerScene());
    const b2Vec2 start = world->player()->centroid();
    world->setInput(b2Vec2(goals[k], 0), PHAGO_BUTTON_MOVE);
    for (int i = 0; i < 120; ++i) world->step(1); // 2 s
    const b2Vec2 end = world->player()->centroid();
    travelled[k] = end.x - start.x;
    EXPECT_LT(std::fabs(end.y - start.y), 1.0f);
  }
  EXPECT_GT(travelled[0], 2.0f);
  EXPECT_NEAR(travelled[0], travelled[1], 0.15f * travelled[1]);
}

TEST(Amoeba, StopsWhenTheButtonIsReleased) {
  auto world = makeWorld(lonePlayerScene());
  world->setInput(b2Vec2(50, 0), PHAGO_BUTTON_MOVE);
  for (int i = 0; i < 60; ++i) world->step(1);
  world->setInput(b2Vec2(50, 0), 0);
  for (int i = 0; i < 120; ++i) world->step(1);
  const float x = world->player()->centroid().x;
  for (int i = 0; i < 60; ++i) world->step(1);
  EXPECT_NEAR(world->player()->centroid().x, x, 0.2f) << "low Reynolds number: no coasting";
}

TEST(Amoeba, GoalOnTheCentroidProducesNoNaN) {
  auto world = makeWorld(lonePlayerScene());
  for (int i = 0; i < 120; ++i) {
    const b2Vec2 c = world->player()->centroid();
    world->setInput(c, PHAGO_BUTTON_MOVE);
    world->step(1);
  }
  for (b2Body* b : world->player()->links()) {
    ASSERT_TRUE(std::isfinite(b->GetPosition().x) && std::isfinite(b->GetPosition().y));
  }
  EXPECT_EQ(world->particlesOutside(), 0u);
}

// Ids once packed the cell id above 20 bits of a per-cell counter, so a cell's millionth
// particle took the next cell's ids. Two cells share one world counter started just below 2^20:
// every particle they create (fill, growth, a quality change) keeps a unique id past that limit.
TEST(Amoeba, ParticleIdsStayUniqueAcrossCellsPastTheOldPackingLimit) {
  const SceneSpec scene = parseOrFail(R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":120},
    "amoebas":[{"x":-20,"y":0,"radius":9},{"x":20,"y":0,"radius":9}]})");
  b2World box(b2Vec2(0, 0));
  Rng rng(7);
  const uint32_t start = (1u << 20) - 100;
  ParticleIds ids{start};
  Amoeba a(box, scene.amoebas[0], scene.physics, 1, rng, ids);
  Amoeba b(box, scene.amoebas[1], scene.physics, 2, rng, ids);
  a.grow(20);
  for (int i = 0; i < 30; ++i) a.applyGrowth();
  const float r = a.spec().cytoplasm.particleRadius;
  b.reparameterize(b.spec().chain.linkSpacing, 0.8f * r); // re-creates particles
  box.Step(1.0f / 60, 8, 3, 3);

  std::set<uint32_t> seen;
  for (const Amoeba* cell : {&a, &b})
    for (int32 i = 0; i < cell->particleCount(); ++i) {
      const uint32_t id = cell->particleTag(i).id;
      EXPECT_TRUE(seen.insert(id).second) << "id " << id << " twice";
      EXPECT_GE(id, start);
    }
  EXPECT_GT(*seen.rbegin(), 1u << 20) << "the test must cross the old limit";
}

// Generation: 0 for the initial fill, n for the growth after the n-th meal; a quality change that
// re-creates particles keeps each one's generation.
TEST(Amoeba, ParticlesKeepTheGenerationOfTheGrowthTheyCameFrom) {
  auto world = makeWorld(lonePlayerScene());
  Amoeba& a = *world->player();
  const int32_t initial = a.particleCount();
  a.grow(10);
  for (int i = 0; i < 40; ++i) a.applyGrowth();
  a.grow(10);
  for (int i = 0; i < 40; ++i) a.applyGrowth();
  std::map<uint32_t, int> byGeneration;
  const int32_t before = a.particleCount();
  for (int32 i = 0; i < before; ++i) byGeneration[a.particleTag(i).generation]++;
  EXPECT_EQ(byGeneration[0], initial);
  EXPECT_GT(byGeneration[1], 0);
  EXPECT_GT(byGeneration[2], 0);
  EXPECT_EQ(byGeneration.size(), 3u);

  const float r = a.spec().cytoplasm.particleRadius;
  a.reparameterize(a.spec().chain.linkSpacing, 0.7f * r);
  world->step(1);
  std::map<uint32_t, int> after;
  for (int32 i = 0; i < a.particleCount(); ++i) after[a.particleTag(i).generation]++;
  EXPECT_EQ(after.size(), 3u);
  // About twice the particles, in about the same proportions.
  EXPECT_GT(a.particleCount(), 3 * before / 2);
  for (const auto& [generation, n] : byGeneration)
    EXPECT_NEAR(double(after[generation]) / a.particleCount(), double(n) / before, 0.05) << "generation " << generation;
}

// A cell pressed into a deep fold: the slot's edge runs 0.3 past the outline's centroid, which
// is inside the outline but within a link's radius of the chain. Grown cytoplasm is born clear of
// the chain: born at that centroid, a batch lay across the chain and a particle was outside
// (30-minute survival soak, low, round 2 step 6659).
TEST(Amoeba, GrownParticlesAreBornClearOfTheChainWhenTheCentroidLiesInAFold) {
  auto world = makeWorld(lonePlayerScene());
  Amoeba& a = *world->player();
  const size_t n = a.links().size();
  // A circle of radius 9 about the origin with a slot 1.6 wide cut from its right edge to x -1,
  // its lower edge at y 0.3: the path, then n links spread along it by arc length.
  const float R = 9, lo = 0.3f, hi = 1.9f, tip = -1;
  std::vector<b2Vec2> path;
  const float a0 = std::asin(hi / R), a1 = 2 * b2_pi + std::asin(lo / R);
  for (int k = 0; k <= 200; ++k) {
    const float t = a0 + (a1 - a0) * float(k) / 200;
    path.push_back(R * b2Vec2(std::cos(t), std::sin(t)));
  }
  for (int k = 1; k <= 20; ++k) path.push_back(b2Vec2(R * std::cos(std::asin(lo / R)) + (tip - R) * float(k) / 20, lo));
  for (int k = 1; k < 20; ++k) path.push_back(b2Vec2(tip + (R - tip) * float(k) / 20, hi));
  std::vector<float> along{0};
  for (size_t k = 1; k <= path.size(); ++k) along.push_back(along.back() + (path[k % path.size()] - path[k - 1]).Length());
  for (size_t i = 0, k = 0; i < n; ++i) {
    const float s = along.back() * float(i) / float(n);
    while (along[k + 1] < s) ++k;
    const float f = (s - along[k]) / (along[k + 1] - along[k]);
    a.links()[i]->SetTransform(path[k] + f * (path[(k + 1) % path.size()] - path[k]), 0);
  }
  EventList events;
  a.measure(events);
  const auto& o = a.outline();
  auto fromChain = [&](b2Vec2 p) {
    float least = b2_maxFloat;
    for (size_t k = 0; k < o.size(); ++k) {
      const b2Vec2 u = o[k], e = o[(k + 1) % o.size()] - u;
      const float t = std::fmax(0.f, std::fmin(1.f, b2Dot(p - u, e) / e.LengthSquared()));
      least = std::fmin(least, (p - (u + t * e)).Length());
    }
    return least;
  };
  ASSERT_TRUE(pointInPolygon(o.data(), o.size(), a.centroid())) << "the test needs the centroid inside";
  ASSERT_LT(fromChain(a.centroid()), a.linkRadius()) << "and in the fold, within a link's radius of the chain";

  const int32_t before = a.particleCount();
  const float r = a.spec().cytoplasm.particleRadius;
  a.grow(float(a.spec().cytoplasm.growthPerStep) * b2_pi * r * r);
  a.applyGrowth();
  ASSERT_EQ(a.particleCount(), before + a.spec().cytoplasm.growthPerStep);
  const b2Vec2* pos = a.particles().GetPositionBuffer();
  for (int32 i = before; i < a.particleCount(); ++i) {
    EXPECT_TRUE(pointInPolygon(o.data(), o.size(), pos[i])) << "particle " << i << " born outside";
    EXPECT_GE(fromChain(pos[i]), a.linkRadius() + r) << "particle " << i << " born on the chain";
  }
}
