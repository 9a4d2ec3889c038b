// Property: any sequence of quality changes, with or without steps between them, leaves a cell
// with the area, particle count, link count and rest length that one change to the last level
// gives, and every invariant holds. Sequences are drawn from a fixed seed.
#include <random>

#include "invariants.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

struct Size {
  int32_t particles;
  size_t links;
  float area, restLength;
  int32_t initialParticles;
  bool operator==(const Size& o) const {
    return particles == o.particles && links == o.links && area == o.area && restLength == o.restLength &&
           initialParticles == o.initialParticles;
  }
};

// The shipped scenes' cell (maxStretch 1.15, so every level keeps its links closed), alone.
const std::string kScene = R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":120},
  "amoebas":[{"x":0,"y":0,"radius":9,"player":true,"chain":{"maxStretch":1.15},"cytoplasm":{"fill":0.78}}]})";

std::ostream& operator<<(std::ostream& out, const Size& s) {
  return out << s.particles << " particles, " << s.links << " links, area " << s.area << ", rest " << s.restLength;
}

Size size(const World& w) {
  const Amoeba& a = *w.player();
  return {a.particleCount(), a.links().size(), a.area(), a.restLength(), a.initialParticles()};
}

void expectInvariants(const World& w, const std::string& where) {
  const auto v = checkInvariants(w);
  EXPECT_FALSE(v) << where << ": " << (v ? describe(*v) : "");
}

} // namespace

TEST(QualitySequence, AnySequenceEndsWhereOneChangeToTheLastLevelDoes) {
  std::vector<QualitySpec> pool = levels();
  // Off-grid levels too: arbitrary valid scales.
  std::mt19937 rng(20261215);
  for (int i = 0; i < 4; ++i) {
    QualitySpec q = pool[size_t(i)];
    q.particleScale = std::uniform_real_distribution<float>(0.8f, 1.6f)(rng);
    q.linkScale = std::uniform_real_distribution<float>(0.8f, 1.1f)(rng);
    pool.push_back(q);
  }
  const std::string& scene = kScene;
  for (int trial = 0; trial < 24; ++trial) {
    const int length = std::uniform_int_distribution<int>(1, 7)(rng);
    const bool steps = trial % 2 == 1; // half the sequences step between changes, half never do
    auto w = makeWorld(scene, 3);
    std::string error, trace;
    size_t last = 0;
    for (int k = 0; k < length; ++k) {
      last = std::uniform_int_distribution<size_t>(0, pool.size() - 1)(rng);
      ASSERT_TRUE(w->setQuality(pool[last], error)) << error;
      trace += " " + pool[last].name;
      if (steps) w->step(std::uniform_int_distribution<int>(0, 12)(rng));
      expectInvariants(*w, "trial " + std::to_string(trial) + " after" + trace);
    }
    auto control = makeWorld(scene, 3);
    ASSERT_TRUE(control->setQuality(pool[last], error)) << error;
    EXPECT_EQ(size(*w), size(*control)) << "trial " << trial << ":" << trace;
    w->step(10);
    expectInvariants(*w, "trial " + std::to_string(trial) + " 10 steps after" + trace);
  }
}

TEST(QualitySequence, TwoChangesWithoutAStepDoNotInflateTheCell) {
  const auto l = levels(); // low, medium, high, ultra
  auto once = makeWorld(kScene, 1), thrice = makeWorld(kScene, 1);
  std::string error;
  ASSERT_TRUE(once->setQuality(l[3], error));
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(thrice->setQuality(l[0], error));
    ASSERT_TRUE(thrice->setQuality(l[3], error));
  }
  EXPECT_EQ(size(*thrice), size(*once));
  thrice->step(1);
  once->step(1);
  EXPECT_EQ(size(*thrice), size(*once)) << "nothing left for LiquidFun's lazy destruction to remove";
}

TEST(QualitySequence, SwitchingEveryTenStepsKeepsTheChainLength) {
  const auto l = levels();
  auto w = makeWorld(kScene, 2), control = makeWorld(kScene, 2);
  std::string error;
  for (int i = 0; i < 200; ++i) {
    ASSERT_TRUE(w->setQuality(l[i % 2 ? 3 : 0], error));
    w->step(10);
  }
  ASSERT_TRUE(control->setQuality(l[3], error));
  EXPECT_EQ(size(*w), size(*control));
  expectInvariants(*w, "after 200 switches");
}
