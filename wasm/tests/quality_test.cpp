// Quality levels (public/quality.json) on the demo scene, switching at run time, and level of detail.
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "invariants.h"
#include "phago.h"
#include "platelet.h"
#include "polygon.h"
#include "quality.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

void apply(World& w, const QualitySpec& q) {
  std::string error;
  ASSERT_TRUE(w.setQuality(q, error)) << error;
}

bool finite(const World& w) {
  for (const b2Body* b = const_cast<World&>(w).box2d().GetBodyList(); b; b = b->GetNext())
    if (!std::isfinite(b->GetPosition().x) || !std::isfinite(b->GetPosition().y)) return false;
  return true;
}

// The game's player alone in its dish crawling right: body lengths per simulated second between
// 2 and 5 s, once the crawl is steady (as scripts/bench/pace.mjs measures it).
float crawlSpeed(const QualitySpec& q) {
  auto scene = nlohmann::json::parse(readScene("game"));
  for (const char* list : {"platelets", "agar", "rigidCells"}) scene[list] = nlohmann::json::array();
  scene["microscope"].erase("names"); // display names per entry of the lists just emptied
  auto w = makeWorld(scene.dump(), 1);
  std::string error;
  EXPECT_TRUE(w->setQuality(q, error)) << error;
  const float body = 2 * std::sqrt(w->player()->area() / b2_pi);
  const int start = int(std::lround(2 / w->timeStep())), end = int(std::lround(5 / w->timeStep()));
  float x0 = 0;
  for (int i = 1; i <= end; ++i) {
    w->setInput(w->player()->centroid() + b2Vec2(1e3f, 0), PHAGO_BUTTON_MOVE);
    w->step(1);
    if (i == start) x0 = w->player()->centroid().x;
  }
  EXPECT_EQ(w->particlesOutside(), 0u) << q.name;
  return (w->player()->centroid().x - x0) / 3 / body;
}

} // namespace

TEST(Quality, FileHasTheFourNamedLevels) {
  const auto l = levels();
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0].name, "low");
  EXPECT_EQ(l[1].name, "medium");
  EXPECT_EQ(l[2].name, "high");
  EXPECT_EQ(l[3].name, "ultra");
}

TEST(Quality, EveryLevelRunsTheDemoWithItsInvariants) {
  for (const QualitySpec& q : levels()) {
    auto world = makeWorld(readScene("demo"), 4);
    apply(*world, q);
    world->setView(world->player()->centroid(), b2Vec2(40, 25));
    const int steps = int(20 / world->timeStep());
    for (int i = 0; i < steps; ++i) {
      const float t = float(i) / float(steps) * 2 * b2_pi;
      world->setInput(b2Vec2(40 * std::cos(t), 30 * std::sin(t)), PHAGO_BUTTON_MOVE);
      world->setView(world->player()->centroid(), b2Vec2(40, 25));
      world->step(1);
      ASSERT_EQ(world->particlesOutside(), 0u) << q.name << " step " << i;
      ASSERT_LE(world->player()->maxStretch(), world->player()->spec().chain.maxStretch + 0.02f) << q.name;
    }
    EXPECT_TRUE(finite(*world)) << q.name;
  }
}

TEST(Quality, SwitchingLevelsAtRunTimeLosesNothing) {
  auto world = makeWorld(readScene("demo"), 4);
  const auto l = levels();
  const size_t platelets = world->platelets().size(), agar = world->agar().size();
  const float area = world->player()->area();
  for (int round = 0; round < 2; ++round) {
    for (const QualitySpec& q : {l[0], l[3], l[1], l[2]}) {
      apply(*world, q);
      for (int i = 0; i < 120; ++i) {
        world->setInput(b2Vec2(30, 10), PHAGO_BUTTON_MOVE);
        world->step(1);
        ASSERT_EQ(world->particlesOutside(), 0u) << q.name << " step " << i;
      }
      EXPECT_EQ(world->platelets().size(), platelets);
      EXPECT_EQ(world->agar().size() + world->player()->consumedAgar, agar);
      EXPECT_NEAR(world->player()->area(), area, 0.03f * area) << "cytoplasm area is kept at " << q.name;
      EXPECT_EQ(world->timeStep(), world->scene().physics.timeStep / float(q.substeps));
    }
  }
  EXPECT_TRUE(finite(*world));
}

TEST(Quality, InvalidLevelIsRefusedAndChangesNothing) {
  auto world = makeWorld(readScene("demo"), 4);
  QualitySpec q;
  q.linkScale = 1.3f; // would open gaps between links at the demo's spacing and cap
  std::string error;
  const auto links = world->player()->links().size();
  EXPECT_FALSE(world->setQuality(q, error));
  EXPECT_EQ(error, "quality: linkScale: amoebas[0] would open gaps between its links");
  EXPECT_EQ(world->player()->links().size(), links);
  const std::string bad = R"({"substeps":0})";
  EXPECT_EQ(parseQuality(bad.data(), uint32_t(bad.size())).error, "quality: substeps: must be an integer between 1 and 8");
}

// The drive sets the crawl velocity and its damping scales with the step, so how far the cell gets
// is a function of simulated time, not of how many physics steps it is cut into.
TEST(Quality, CrawlSpeedPerSimulatedSecondIsTheSameAtOneAndTwoSubsteps) {
  QualitySpec one = levels()[2], two = one; // high, then high cut into two substeps
  two.substeps = 2;
  const float v1 = crawlSpeed(one), v2 = crawlSpeed(two);
  EXPECT_GT(v1, 0.2f) << "the player must actually crawl";
  EXPECT_NEAR(v2 / v1, 1, 0.1) << v1 << " vs " << v2 << " body lengths/s";
}

TEST(Quality, EveryLevelCrawlsAtTheSameBodyLengthsPerSecondWithin10Percent) {
  const float high = crawlSpeed(levels()[2]);
  for (const QualitySpec& q : levels()) EXPECT_NEAR(crawlSpeed(q) / high, 1, 0.1) << q.name << " against high " << high;
}

TEST(LevelOfDetail, FarPlateletsBecomeDiscsAndReturnWithoutPopOrLoss) {
  auto world = makeWorld(readScene("demo"), 4);
  QualitySpec q = levels()[2];
  apply(*world, q);
  const size_t count = world->platelets().size();
  // Everything far away: a tiny view in one corner.
  world->setView(world->dish().min, b2Vec2(1, 1));
  world->step(1);
  EXPECT_LT(world->fullDetailPlatelets(), int(count) / 4);
  const int bodiesFar = world->dynamicBodies();
  // Where every platelet is drawn, just before it comes back into view.
  std::vector<std::vector<b2Vec2>> before;
  for (const auto& p : world->platelets()) {
    std::vector<b2Vec2> v;
    for (int i = 0; i < p->vertexCount(); ++i) v.push_back(p->vertex(i));
    before.push_back(v);
  }
  world->setView(b2Vec2(0, 0), b2Vec2(1e4f, 1e4f));
  world->step(1);
  EXPECT_EQ(world->fullDetailPlatelets(), int(count));
  EXPECT_GT(world->dynamicBodies(), bodiesFar);
  EXPECT_EQ(world->platelets().size(), count);
  float worst = 0;
  for (size_t k = 0; k < count; ++k)
    for (int i = 0; i < world->platelets()[k]->vertexCount(); ++i)
      worst = std::fmax(worst, (world->platelets()[k]->vertex(i) - before[k][size_t(i)]).Length());
  EXPECT_LT(worst, 0.05f) << "restored rings sit where the discs were drawn";
}

TEST(LevelOfDetail, ARoundTripKeepsPlateletsAtTheirPlaces) {
  auto world = makeWorld(readScene("demo"), 4);
  apply(*world, levels()[1]);
  std::vector<b2Vec2> kernels;
  for (const auto& p : world->platelets()) kernels.push_back(p->kernel()->GetPosition());
  for (int trip = 0; trip < 5; ++trip) {
    world->setView(world->dish().max, b2Vec2(1, 1));
    world->step(2);
    world->setView(b2Vec2(0, 0), b2Vec2(1e4f, 1e4f));
    world->step(2);
  }
  float worst = 0;
  for (size_t k = 0; k < kernels.size(); ++k)
    worst = std::fmax(worst, (world->platelets()[k]->kernel()->GetPosition() - kernels[k]).Length());
  EXPECT_LT(worst, 0.2f);
}

TEST(LevelOfDetail, FarRigidCellsSleepAndWake) {
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":200,"height":100},
    "rigidCells":[{"at":[[-80,0],[80,0]],"length":12}]})");
  QualitySpec q;
  q.detailDistance = 20;
  apply(*world, q);
  world->setView(b2Vec2(-80, 0), b2Vec2(10, 10));
  world->step(1);
  EXPECT_FALSE(world->rigidCells()[0]->dormant);
  EXPECT_TRUE(world->rigidCells()[1]->dormant);
  const b2Vec2 at = world->rigidCells()[1]->position();
  world->step(60);
  EXPECT_LT((world->rigidCells()[1]->position() - at).Length(), 0.05f) << "asleep: its AI does not move it";
  world->setView(b2Vec2(80, 0), b2Vec2(10, 10));
  world->step(60);
  EXPECT_FALSE(world->rigidCells()[1]->dormant);
  EXPECT_GT((world->rigidCells()[1]->position() - at).Length(), 0.1f) << "awake again, its AI moves it";
}

// 30-minute survival soak, medium: a rival that had dented an anchored red cell drew back a little
// (it gave back a digested prey's room), the ring no longer touched it, and, far from the view, it
// became its disc there at the rest shape, overlapping the rival's chain (links to 1.27x). A ring
// is simplified only where its disc would touch no cell.
TEST(LevelOfDetail, ARedCellBecomesItsDiscOnlyWhereTheDiscTouchesNoCell) {
  for (const QualitySpec& q : levels()) {
    if (!q.plateletRings || q.detailDistance > 100) continue; // rings everywhere, or discs everywhere
    auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":400,"height":80},
      "amoebas":[{"x":-12,"y":0,"radius":9,"player":true,"speed":4,
        "chain":{"linkRadius":0.78,"linkSpacing":1.2,"maxStretch":1.15,"density":1.0}}],
      "platelets":[{"at":[[3,0]],"radius":5}]})");
    apply(*world, q);
    const Platelet& red = *world->platelets()[0];
    const Amoeba& cell = *world->player();
    int overlapped = 0, asDisc = 0;
    const int steps = int(12 / world->timeStep());
    for (int i = 0; i < steps; ++i) {
      const float t = float(i) * world->timeStep();
      // In view it is a ring and the cell crawls into it; then the view leaves (the ring may be
      // simplified), the cell presses on and draws back, slowly, as a rival does.
      world->setView(t < 4 ? b2Vec2(0, 0) : world->dish().max, t < 4 ? b2Vec2(100, 100) : b2Vec2(1, 1));
      world->setInput(t < 6 ? b2Vec2(40, 0) : b2Vec2(-40, 0), t < 6 || t > 7 ? PHAGO_BUTTON_MOVE : 0u);
      world->step(1);
      if (auto v = checkInvariants(*world)) FAIL() << q.name << " step " << i << ": " << describe(*v);
      if (red.model() != Platelet::Model::Disc) continue;
      ++asDisc;
      for (const b2Body* link : cell.links())
        if ((link->GetPosition() - red.kernel()->GetPosition()).Length() < red.radius() + cell.linkRadius() - 0.05f)
          ++overlapped;
    }
    EXPECT_GT(asDisc, 0) << q.name << ": once the cell has gone, far from the view, it is simplified";
    EXPECT_EQ(overlapped, 0) << q.name << ": links inside the disc";
  }
}
