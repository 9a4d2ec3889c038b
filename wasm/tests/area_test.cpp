// The cell keeps its area (issue 13): the chain's constant-volume joint holds the target over a
// crawl at every quality level, through growth, consumption, quality changes and a narrow gap,
// and still deforms: the membrane's reserve and the cortex let it change shape at constant area.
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

TEST(Area, TheCrawlingCellStillDeformsAtConstantAreaAtEveryQualityLevel) {
  // Roundness 4 pi A / P^2 of the chain, averaged over 30 s of the bench session. Before the
  // area constraint the demo's crawl gave 0.78, by shrinking; at constant area it must reach it
  // by changing shape, opening the membrane's folds, without a link past its rope cap.
  for (const QualitySpec& q : levels()) {
    auto world = makeWorld(readScene("demo"));
    std::string error;
    ASSERT_TRUE(world->setQuality(q, error)) << error;
    const Amoeba& a = *world->player();
    double sum = 0;
    const int steps = int(30 / world->timeStep());
    for (int i = 0; i < steps; ++i) {
      sessionStep(*world);
      sum += bench::roundness(a.outline());
      ASSERT_LE(a.maxStretch(), a.spec().chain.maxStretch + 0.02f) << q.name << " step " << i;
    }
    EXPECT_LE(sum / steps, 0.78) << q.name;
    const float reserve = a.spec().chain.reserve, cap = a.spec().chain.maxStretch;
    EXPECT_GE(sum / steps, 1 / (reserve * reserve * cap * cap)) << q.name << ": no rounder than the membrane allows";
  }
}

TEST(Area, AtRestTheCortexDrawsTheCellRound) {
  // The cortical tension (ChainSpec::tensionHz) draws the membrane's folds in: a cell left alone
  // is a circle of its area, not the creased outline a longer rigid chain would force.
  auto world = makeWorld(lonePlayerScene());
  const Amoeba& a = *world->player();
  for (int i = 0; i < 180; ++i) {
    world->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE);
    world->step(1);
  }
  EXPECT_LT(bench::roundness(a.outline()), 0.9f) << "crawling, it is not round";
  for (int i = 0; i < 600; ++i) {
    world->setInput(a.centroid(), 0);
    world->step(1);
  }
  EXPECT_GT(bench::roundness(a.outline()), 0.97f);
  EXPECT_NEAR(chainArea(a), a.areaConstraint()->target(), 0.01f * a.areaConstraint()->target());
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
  auto world = makeWorld(agarLineScene(10));
  const Amoeba& a = *world->player();
  const float target0 = a.areaConstraint()->cytoplasm();
  float last = target0;
  for (int i = 0; i < int(40 / world->timeStep()); ++i) {
    world->setInput(b2Vec2(70, 0), PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
    world->step(1);
    const float t = a.areaConstraint()->cytoplasm();
    ASSERT_GE(t, last) << "step " << i;
    last = t;
    // The chain holds the cytoplasm and the pellets taken in, never less than the cytoplasm.
    ASSERT_GE(a.areaConstraint()->target(), t) << "step " << i;
    ASSERT_GE(chainArea(a), 0.97f * a.areaConstraint()->target()) << "step " << i;
    ASSERT_EQ(world->particlesOutside(), 0u) << "step " << i;
  }
  EXPECT_GE(a.consumedAgar, 5u);
  EXPECT_GT(last, target0);
}

TEST(Area, ASwallowedCellMakesRoomForItselfInsteadOfSqueezingTheCytoplasm) {
  // A paramecium pulled in takes its place in the chain beside the cytoplasm (a phagosome):
  // the target rises by its area at its current scale, a little each step, and falls once it
  // is being digested (its ring shrinks, World::inclusions), while the cytoplasm's share never changes.
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4}],
    "rigidCells":[{"at":[[-4,0]],"length":12,"speed":0}]})");
  const Amoeba& a = *world->player();
  const RigidCell& r = *world->rigidCells()[0];
  const float cytoplasm = a.areaConstraint()->cytoplasm();
  float last = a.areaConstraint()->target();
  int steps = 0;
  for (; steps < 600 && r.stage != Stage::Absorbed; ++steps) {
    world->setInput(b2Vec2(10, 0), PHAGO_BUTTON_MOVE);
    world->step(1);
    const float t = a.areaConstraint()->target();
    ASSERT_LE(std::fabs(t - last), CellArea::kInclusionRate * cytoplasm * 1.001f) << "step " << steps;
    last = t;
  }
  ASSERT_EQ(r.stage, Stage::Absorbed);
  for (int i = 0; i < 120; ++i) {
    world->setInput(a.centroid(), 0);
    world->step(1);
  }
  const float held = r.area() * r.scale() * r.scale();
  EXPECT_FLOAT_EQ(a.areaConstraint()->cytoplasm(), cytoplasm);
  EXPECT_NEAR(a.areaConstraint()->target(), cytoplasm + held, 1e-3f * cytoplasm);
  EXPECT_NEAR(chainArea(a), a.areaConstraint()->target(), 0.03f * a.areaConstraint()->target());
  for (int i = 0; i < 600 && world->rigidCells().size(); ++i) {
    world->setInput(a.centroid(), PHAGO_BUTTON_CONSUME);
    world->step(1);
  }
  EXPECT_TRUE(world->rigidCells().empty()) << "digested";
  for (int i = 0; i < 600; ++i) {
    world->setInput(a.centroid(), 0);
    world->step(1);
  }
  EXPECT_GT(a.areaConstraint()->cytoplasm(), cytoplasm) << "what it digested grew the cytoplasm";
  EXPECT_NEAR(a.areaConstraint()->target(), a.areaConstraint()->cytoplasm(), 1e-3f * cytoplasm);
  EXPECT_EQ(world->particlesOutside(), 0u);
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

TEST(Squeeze, ACellPressedFlatterThanItsMembraneAllowsKeepsItsLinksWithinTheirCaps) {
  // Survival soak, low: a rival pressed into a corner by the wall, red cells and another rival was
  // forced less round than its membrane allows (roundness below 1 / reserve^2, 0.56); the area
  // joint held the area against the ropes and its free links crept past their caps. Two plates
  // pressing a resting cell to under half its diameter force the same: the cytoplasm gives, not the ropes.
  const SceneSpec demo = parseOrFail(readScene("demo"));
  const AmoebaSpec& spec = demo.amoebas[0];
  for (const QualitySpec& q : levels()) {
    float gap = 0;
    auto w = bench::squeezeWorld(spec, q, 0.75f, gap);
    ASSERT_TRUE(w);
    const Amoeba& a = *w->player();
    const float half = bench::cellDiameter(spec) * 0.5f + 1, stop = 0.22f * bench::cellDiameter(spec) + 1;
    b2Body* plates[2];
    for (int k = 0; k < 2; ++k) {
      b2BodyDef def;
      def.type = b2_kinematicBody;
      def.position.Set(a.centroid().x, a.centroid().y + (k ? half : -half));
      plates[k] = w->box2d().CreateBody(&def);
      tag(plates[k], Kind::Wall, 0);
      b2PolygonShape box;
      box.SetAsBox(20, 1);
      b2FixtureDef fixture;
      fixture.shape = &box;
      fixture.filter.categoryBits = kWall;
      plates[k]->CreateFixture(&fixture);
    }
    float maxStretch = 0, roundness = 1;
    while (w->time() < 15) {
      for (int k = 0; k < 2; ++k) {
        const float dy = plates[k]->GetPosition().y - a.centroid().y;
        plates[k]->SetLinearVelocity(b2Vec2(0, std::fabs(dy) > stop ? (k ? -0.5f : 0.5f) : 0.0f));
      }
      w->setInput(a.centroid(), 0);
      w->step(1);
      maxStretch = std::fmax(maxStretch, a.maxStretch());
      roundness = std::fmin(roundness, bench::roundness(a.outline()));
    }
    EXPECT_LT(roundness, 0.6f) << q.name << ": pressed flatter than the membrane allows";
    EXPECT_LE(maxStretch, spec.chain.maxStretch + 0.02f) << q.name; // the invariant's slop
    EXPECT_EQ(w->particlesOutside(), 0u) << q.name;
  }
}
