// The two stability bugs of thesis 4.2.2, driven hard: improper absorption (a rigid cell
// squeezing between stretched links) and leakage when the cell grows.
#include <cmath>
#include <iterator>

#include "greedy_player.h"
#include "invariants.h"
#include "polygon.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

TEST(Stress, RigidCellPushedIntoTheFrontForAMinuteNeverEntersImproperly) {
  // Too big to absorb, pinned against the wall, pushed by the player's front from varying angles.
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":80,"height":60},
    "amoebas":[{"x":-15,"y":0,"radius":9,"player":true,"speed":6}],
    "rigidCells":[{"at":[[28,0]],"length":20,"speed":0}]})");
  const RigidCell& r = *world->rigidCells()[0];
  const Amoeba& cell = *world->player();
  ASSERT_LT(cell.area(), world->scene().absorption.ratio * r.area());
  const int steps = int(60 / world->scene().physics.timeStep);
  float maxStretch = 0;
  for (int i = 0; i < steps; ++i) {
    const float wobble = 6 * std::sin(i * 0.01f);
    world->setInput(r.position() + b2Vec2(0, wobble), PHAGO_BUTTON_MOVE);
    world->step(1);
    maxStretch = std::fmax(maxStretch, cell.maxStretch());
    ASSERT_EQ(world->absorption().improperEntries(), 0u) << "step " << i;
    ASSERT_FALSE(pointInPolygon(cell.outline().data(), cell.outline().size(), r.position())) << "step " << i;
  }
  EXPECT_LE(maxStretch, cell.spec().chain.maxStretch + 0.02f);
  EXPECT_EQ(r.stage, Stage::Free);
  EXPECT_EQ(world->particlesOutside(), 0u);
}

TEST(Stress, SecondRigidCellPushedWhileOneIsInsideStaysOutside) {
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":100,"height":60},
    "amoebas":[{"x":-25,"y":0,"radius":9,"player":true,"speed":5}],
    "rigidCells":[{"at":[[-12,0],[20,0]],"length":9,"speed":0}]})");
  const RigidCell& first = *world->rigidCells()[0];
  const RigidCell& second = *world->rigidCells()[1];
  for (int i = 0; i < 3600; ++i) {
    world->setInput(b2Vec2(48, std::sin(i * 0.013f) * 8), PHAGO_BUTTON_MOVE);
    world->step(1);
    ASSERT_EQ(world->absorption().improperEntries(), 0u) << "step " << i;
  }
  EXPECT_EQ(first.stage, Stage::Absorbed);
  EXPECT_EQ(second.stage, Stage::Free);
  EXPECT_EQ(world->particlesOutside(), 0u);
}

TEST(Stress, EatingAgarAfterAgarGrowsTheCellWithoutALeak) {
  // A line of agar ahead; the player crawls along it consuming as it goes.
  auto world = makeWorld(agarLineScene(24, R"(,"absorption":{"growth":3})"));
  const Amoeba& cell = *world->player();
  const float area0 = cell.area();
  const size_t links0 = cell.links().size();
  const int steps = int(90 / world->scene().physics.timeStep);
  uint32_t leaks = 0;
  for (int i = 0; i < steps; ++i) {
    world->setInput(b2Vec2(70, 0), PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
    world->step(1);
    leaks += world->particlesOutside();
    ASSERT_LE(cell.maxStretch(), cell.spec().chain.maxStretch + 0.02f) << "step " << i;
  }
  EXPECT_EQ(leaks, 0u);
  EXPECT_GE(cell.consumedAgar, 15u);
  EXPECT_GT(cell.area(), 1.3f * area0);
  EXPECT_GT(cell.links().size(), links0);
  EXPECT_EQ(world->absorption().improperEntries(), 0u);
}

namespace {

// The game dish at each level of public/quality.json, played by the greedy player of issue 11
// (the nearest free agar, a little past it; consume whenever something is inside). Seeds 1 and 2
// gave improper entries at high and low before the gate was fixed. `phago_bench greedy` runs the
// longer sweep.
constexpr int kGreedyLevels = 4;
constexpr uint32_t kGreedySeeds[] = {1, 2, 3};
constexpr double kGreedySeconds = 60;

class GreedyFeeding : public ::testing::TestWithParam<int> {};

} // namespace

TEST(GreedyFeedingLevels, EveryQualityLevelIsSwept) { EXPECT_EQ(levels().size(), size_t(kGreedyLevels)); }

TEST_P(GreedyFeeding, NoImproperEntryNoLeakAndEveryInvariantEveryStep) {
  const std::vector<QualitySpec> all = levels();
  ASSERT_LT(size_t(GetParam()), all.size());
  const QualitySpec& q = all[size_t(GetParam())];
  uint32_t eaten = 0;
  for (uint32_t seed : kGreedySeeds) {
    auto w = makeWorld(readScene("game"), seed);
    std::string error;
    ASSERT_TRUE(w->setQuality(q, error)) << error;
    uint32_t leaks = 0;
    while (w->time() < kGreedySeconds) {
      bench::greedyInput(*w);
      w->step(1);
      for (const Event& e : w->events()) {
        ASSERT_NE(e.type, EventType::ImproperEntry)
            << q.name << " seed " << seed << " t " << w->time() << ": object " << e.subject << " entered improperly";
        leaks += e.type == EventType::ParticleLeaked;
      }
      if (auto v = checkInvariants(*w)) FAIL() << q.name << " seed " << seed << " t " << w->time() << ": " << describe(*v);
    }
    EXPECT_EQ(leaks, 0u) << q.name << " seed " << seed;
    eaten += w->player()->consumedAgar;
  }
  // The player really fed: the sweep proves nothing if nothing got in.
  EXPECT_GE(eaten, 10u * std::size(kGreedySeeds)) << q.name;
}

// One test per level (by its index in public/quality.json), so ctest can run them side by side.
INSTANTIATE_TEST_SUITE_P(Levels, GreedyFeeding, ::testing::Range(0, kGreedyLevels));
