// The cell keeps its area (issue 13): the chain's constant-volume joint holds the target over a
// crawl at every quality level, through growth, consumption, quality changes and a narrow gap.
#include <cmath>

#include "polygon.h"
#include "scenario.h"
#include "squeeze.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

float chainArea(const Amoeba& a) { return polygonArea(a.outline().data(), a.outline().size()); }

// The bench's session: the figure of eight through the demo dish, the camera on the player.
void sessionStep(World& w) {
  w.setInput(bench::routeGoal(w.dish().min, w.dish().max, w.time()), PHAGO_BUTTON_MOVE);
  w.setView(w.player()->centroid(), b2Vec2(bench::kViewHalfWidth, bench::kViewHalfHeight));
  w.step(1);
}

} // namespace

TEST(Area, EveryAmoebaHoldsItsChainWithAConstantVolumeJoint) {
  auto world = makeWorld(lonePlayerScene());
  const Amoeba& a = *world->player();
  ASSERT_TRUE(a.areaConstraint());
  int joints = 0;
  for (const b2Joint* j = world->box2d().GetJointList(); j; j = j->GetNext()) {
    if (j->GetType() != e_constantVolumeJoint) continue;
    ++joints;
    const auto* v = static_cast<const b2ConstantVolumeJoint*>(j);
    ASSERT_EQ(size_t(v->GetBodyCount()), a.links().size());
    for (size_t i = 0; i < a.links().size(); ++i) EXPECT_EQ(v->GetBodies()[i], a.links()[i]) << "link " << i;
    EXPECT_FLOAT_EQ(v->GetTargetArea(), a.areaConstraint()->target());
  }
  EXPECT_EQ(joints, 1);
  EXPECT_NEAR(a.areaConstraint()->target(), chainArea(a), 1e-3f * chainArea(a));

  auto loose = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":120},
    "amoebas":[{"x":0,"y":0,"radius":9,"player":true,"area":{"hold":false}}]})");
  EXPECT_FALSE(loose->player()->areaConstraint());
}

TEST(Area, HeldWithinTolerancePerStepOverACrawlAtEveryQualityLevel) {
  for (const QualitySpec& q : levels()) {
    auto world = makeWorld(readScene("demo"));
    std::string error;
    ASSERT_TRUE(world->setQuality(q, error)) << error;
    const Amoeba& a = *world->player();
    const float area0 = chainArea(a), cap = a.spec().chain.maxStretch;
    const b2Vec2 start = a.centroid();
    // The issue's targets: 3 % at low, medium, high; 1.5 % at ultra.
    const float tolerance = q.name == "ultra" ? 0.015f : 0.03f;
    for (int i = 0; i < int(20 / world->timeStep()); ++i) {
      sessionStep(*world);
      ASSERT_NEAR(chainArea(a), area0, tolerance * area0) << q.name << " step " << i;
      ASSERT_EQ(world->particlesOutside(), 0u) << q.name << " step " << i;
      ASSERT_LE(a.maxStretch(), cap + 0.02f) << q.name << " step " << i;
    }
    EXPECT_GT((a.centroid() - start).Length(), 30) << q.name << ": the cell must really crawl";
  }
}

TEST(Area, TheCrawlingCellStillDeformsAtConstantArea) {
  // Roundness 4 pi A / P^2 of the chain, averaged over the bench session at the scene's own
  // settings. Before the area constraint the demo's crawl gave 0.78, by shrinking; at constant
  // area it is bounded below by 1 / reserve^2 (0.87 for 1.07) and the cell must use that room.
  auto world = makeWorld(readScene("demo"));
  double sum = 0;
  const int steps = int(30 / world->timeStep());
  for (int i = 0; i < steps; ++i) {
    sessionStep(*world);
    sum += bench::roundness(world->player()->outline());
  }
  const float reserve = world->player()->spec().chain.reserve;
  EXPECT_LE(sum / steps, 0.9);
  EXPECT_LE(sum / steps, 1.02 / (reserve * reserve)) << "it takes the shapes its spare membrane allows";
}

TEST(Area, GrowthRaisesTheTargetSmoothlyAndTheChainFollows) {
  auto world = makeWorld(lonePlayerScene());
  Amoeba& a = *world->player();
  const float target0 = a.areaConstraint()->target();
  const int particles0 = a.particleCount();
  a.grow(0.5f * a.area()); // half as much cytoplasm again
  float last = target0;
  while (a.growing()) {
    world->setInput(a.centroid(), 0);
    world->step(1);
    const float t = a.areaConstraint()->target();
    ASSERT_GE(t, last);
    ASSERT_LE(t - last, 0.02f * target0) << "the target rises a few particles per step";
    last = t;
    ASSERT_EQ(world->particlesOutside(), 0u);
  }
  for (int i = 0; i < 120; ++i) world->step(1);
  // Each particle carries the same share of the target as at creation.
  const float expected = target0 * float(a.particleCount()) / float(particles0);
  EXPECT_NEAR(a.areaConstraint()->target(), expected, 1e-3f * expected);
  EXPECT_GT(a.areaConstraint()->target(), 1.4f * target0);
  EXPECT_NEAR(chainArea(a), a.areaConstraint()->target(), 0.03f * a.areaConstraint()->target());
  EXPECT_EQ(world->particlesOutside(), 0u);
}

TEST(Area, ConsumingWhatIsInsideNeverShrinksTheCell) {
  // A line of agar ahead; the player crawls along it consuming as it goes (as Stress does).
  std::string at = "[";
  for (int i = 0; i < 10; ++i) at += (i ? "," : "") + std::string("[") + std::to_string(-30 + 3.5 * i) + ",0]";
  at += "]";
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":80},
    "amoebas":[{"x":-50,"y":0,"radius":9,"player":true,"speed":4}],
    "agar":[{"at":)" + at + R"(,"radius":0.7}]})");
  const Amoeba& a = *world->player();
  const float target0 = a.areaConstraint()->target();
  float last = target0;
  for (int i = 0; i < int(40 / world->timeStep()); ++i) {
    world->setInput(b2Vec2(70, 0), PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
    world->step(1);
    const float t = a.areaConstraint()->target();
    ASSERT_GE(t, last) << "step " << i;
    last = t;
    ASSERT_GE(chainArea(a), 0.97f * t) << "step " << i;
    ASSERT_EQ(world->particlesOutside(), 0u) << "step " << i;
  }
  EXPECT_GE(a.consumedAgar, 5u);
  EXPECT_GT(last, target0);
}

TEST(Area, AQualityChangeKeepsTheTarget) {
  auto world = makeWorld(readScene("demo"));
  const Amoeba& a = *world->player();
  std::string error;
  for (const QualitySpec& q : levels()) {
    const float target = a.areaConstraint()->target();
    ASSERT_TRUE(world->setQuality(q, error)) << error;
    EXPECT_FLOAT_EQ(a.areaConstraint()->target(), target) << q.name;
    for (int i = 0; i < 120; ++i) sessionStep(*world);
    EXPECT_NEAR(chainArea(a), target, 0.03f * target) << q.name;
    EXPECT_EQ(world->particlesOutside(), 0u) << q.name;
  }
}

TEST(Squeeze, TheCellPassesAGapNarrowerThanItsDiameterByElongatingNotShrinking) {
  const SceneSpec demo = parseOrFail(readScene("demo"));
  const AmoebaSpec& cell = demo.amoebas[0];
  for (const QualitySpec& q : levels()) {
    const bench::Squeeze s = bench::squeeze(cell, q, 0.75f);
    EXPECT_LT(s.gap, 0.8f * bench::cellDiameter(cell));
    EXPECT_TRUE(s.passed) << q.name << " after " << s.seconds << " s";
    EXPECT_LE(s.areaDrift, 0.03f) << q.name;
    EXPECT_GE(s.elongation, 1.4f) << q.name << ": it must lengthen to fit";
    EXPECT_EQ(s.maxOutside, 0u) << q.name;
  }
}
