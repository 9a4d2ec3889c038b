// Hostile scenes and calls: every class of the hostile-input issue (budget, positions, bounds,
// text, handles) is refused cleanly, and what is accepted builds and steps in bounded time.
#include <chrono>
#include <cstdio>
#include <regex>

#include "budget.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

int32_t create(const std::string& json) { return phago_world_create(json.data(), uint32_t(json.size()), 1); }
std::string lastError() { return phago_last_error(); }
std::string scene(const std::string& body) { return R"({"format":"phago-scene","version":1,)" + body + "}"; }

} // namespace

TEST(Budget, TheTwoGibibyteSceneIsRefusedFastNamingItsBiggestPart) {
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(create(scene(R"("dish":{"width":5000,"height":5000},)"
                         R"("rigidCells":[{"count":230,"length":80,"satelliteRadius":0.051,"satelliteSpacing":0.1}])")),
            PHAGO_E_LIMIT);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.05);
  EXPECT_TRUE(std::regex_search(lastError(), std::regex("^scene: budget: .* the biggest part is rigidCells\\[0\\] \\(230 objects")))
      << lastError();
}

TEST(Budget, StepCostIsBudgetedAsWellAsMemory) {
  // Satellites that each overlap 16 neighbours: 52 MB, but a first step of seconds.
  const std::string rings = R"("dish":{"width":5000,"height":5000},"rigidCells":[{"count":6,"length":40,"satelliteRadius":0.6,"satelliteSpacing":0.15}])";
  EXPECT_EQ(create(scene(rings)), PHAGO_E_LIMIT);
  EXPECT_TRUE(std::regex_search(lastError(), std::regex("^scene: budget: one step would take about [0-9,]+ ms, more than the 1,500 ms a step may take; the biggest part is rigidCells\\[0\\]")))
      << lastError();
  const BudgetCheck b = checkBudget(parseScene(scene(rings).data(), uint32_t(scene(rings).size())).scene, QualitySpec{});
  EXPECT_LT(b.total.bytes, kBudget.maxBytes / 4) << "refused for its time, not its memory";
}

TEST(Budget, EveryShippedSceneFitsWithRoomAtEveryLevel) {
  for (const char* name : {"demo", "game", "zoo", "dish-3000", "table41-800", "test-feed", "test-swallow"}) {
    const SceneSpec s = parseOrFail(readScene(name));
    for (const QualitySpec& q : levels()) {
      const BudgetCheck b = checkBudget(s, q);
      EXPECT_TRUE(b.ok) << name << " at " << q.name << ": " << b.error;
    }
  }
}

TEST(Budget, AQualityChangeOverTheBudgetIsRefusedAndChangesNothing) {
  const int32_t w = create(scene(R"("dish":{"width":200,"height":200},"amoebas":[{"radius":50,"cytoplasm":{"particleRadius":0.25}}])"));
  ASSERT_GT(w, 0) << lastError();
  const uint32_t before = phago_world_state(w)[layout::header::kParticlesInWorld];
  const std::string half = R"({"particleScale":0.5})";
  EXPECT_EQ(phago_world_set_quality(w, half.data(), uint32_t(half.size())), PHAGO_E_LIMIT);
  EXPECT_TRUE(std::regex_search(lastError(), std::regex("^quality: amoebas\\[0\\]\\.cytoplasm\\.particleRadius: would create [0-9,]+ particles in one cell, more than 60,000")))
      << lastError();
  EXPECT_EQ(phago_world_state(w)[layout::header::kParticlesInWorld], before);
  phago_world_destroy(w);
}

TEST(Budget, TheEstimateBoundsWhatTheWorldBuilds) {
  for (const char* name : {"demo", "zoo", "table41-800"}) {
    const SceneSpec s = parseOrFail(readScene(name));
    const Estimate e = checkBudget(s, QualitySpec{}).total;
    auto w = makeWorld(readScene(name));
    int bodies = 0, joints = 0;
    for (const b2Body* b = w->box2d().GetBodyList(); b; b = b->GetNext()) ++bodies;
    for (const b2Joint* j = w->box2d().GetJointList(); j; j = j->GetNext()) ++joints;
    w->step(1);
    EXPECT_LE(bodies, e.bodies) << name;
    EXPECT_LE(joints, e.joints) << name;
    EXPECT_LE(w->particleCount(), e.particles) << name;
    EXPECT_LE(w->box2d().GetContactCount(), e.contacts) << name;
  }
}

TEST(Positions, ObjectsGivenByPositionMustNotOverlap) {
  std::string at = "[";
  for (int i = 0; i < 1000; ++i) at += i ? ",[0,0]" : "[0,0]";
  at += "]";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(create(scene(R"("dish":{"width":200,"height":200},"agar":[{"at":)" + at + "}]")), PHAGO_E_SCENE);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.05);
  EXPECT_EQ(lastError(), "scene: agar[0].at[1]: overlaps agar[0].at[0] (objects given by position must not overlap at their largest size)");
  // Across kinds and groups, at the largest size of each.
  EXPECT_EQ(create(scene(R"("agar":[{"at":[[10,0]],"radius":[0.5,1]}],"platelets":[{"at":[[4,0]],"radius":[4.4,5.4]}])")),
            PHAGO_E_SCENE);
  EXPECT_EQ(lastError(), "scene: agar[0].at[0]: overlaps platelets[0].at[0] (objects given by position must not overlap at their largest size)");
  EXPECT_EQ(create(scene(R"("amoebas":[{"x":-20,"y":0},{"x":-5,"y":0}])")), PHAGO_E_SCENE);
  EXPECT_EQ(lastError(), "scene: amoebas[0]: overlaps amoebas[1] (objects given by position must not overlap at their largest size)");
  // Just clear is fine; an object may start on a cell (half swallowed).
  const int32_t w = create(scene(R"("agar":[{"at":[[10.61,0]],"radius":[0.5,1]}],"platelets":[{"at":[[4,0]],"radius":[4.4,5.4]}],)"
                                 R"("amoebas":[{"x":-8,"y":0}])"));
  EXPECT_GT(w, 0) << lastError();
  phago_world_destroy(w);
}

TEST(Positions, EveryPositionedKindMustLieInsideTheDish) {
  const struct { const char* body; const char* error; } cases[] = {
      {R"("agar":[{"at":[[0,0],[84.5,0]],"radius":0.6}])", "scene: agar[0].at[1]: lies outside the dish"},
      {R"("platelets":[{"at":[[0,-58]]}])", "scene: platelets[0].at[0]: lies outside the dish"},
      {R"("rigidCells":[{"at":[[-80,0]],"length":12}])", "scene: rigidCells[0].at[0]: lies outside the dish"},
      {R"("amoebas":[{"x":80,"y":0}])", "scene: amoebas[0]: lies outside the dish"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(create(scene(R"("dish":{"width":170,"height":120},)" + std::string(c.body))), PHAGO_E_SCENE) << c.body;
    EXPECT_EQ(lastError(), c.error);
  }
}

TEST(SceneText, ANulByteIsRefusedNotTheEndOfTheText) {
  const std::string text = std::string(R"({"format":"phago-scene","version":1})") + '\0' + "garbage";
  EXPECT_EQ(phago_world_create(text.data(), uint32_t(text.size()), 1), PHAGO_E_SCENE);
  EXPECT_EQ(lastError(), "scene: (document): contains a NUL byte at offset 36");
}

TEST(SceneText, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep(4u << 20, '[');
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(create(deep), PHAGO_E_LIMIT);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.5);
  EXPECT_EQ(lastError(), "scene: (document): nested deeper than 32 levels");
  // Brackets inside strings do not count; 32 levels are fine.
  std::string ok = scene(R"("name":"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[","dish":{"width":100})");
  const int32_t w = create(ok);
  EXPECT_GT(w, 0) << lastError();
  phago_world_destroy(w);
  std::string nested = std::string(32, '[') + std::string(32, ']');
  EXPECT_EQ(create(nested), PHAGO_E_SCENE) << "32 levels parse (and are not a scene)";
}

TEST(SceneText, TheNameHasALengthLimit) {
  EXPECT_GT(create(scene(R"("name":")" + std::string(200, 'x') + "\"")), 0);
  EXPECT_EQ(create(scene(R"("name":")" + std::string(201, 'x') + "\"")), PHAGO_E_LIMIT);
  EXPECT_EQ(lastError(), "scene: name: longer than 200 bytes");
}

// Every documented range of docs/scenes.md accepts both its ends and refuses just beyond them.
TEST(Bounds, EveryDocumentedBoundIsAcceptedAtItsEnds) {
  struct Bound {
    std::string path; // where the value goes: a JSON template with $ for the value
    double lo, hi;
    bool ends[2] = {true, true}; // an end other rules make unreachable is tested elsewhere
  };
  const std::vector<Bound> bounds = {
      {R"("physics":{"timeStep":$})", 0.001, 0.1},
      {R"("physics":{"velocityIterations":$})", 1, 100},
      {R"("physics":{"particleIterations":$})", 1, 32},
      {R"("physics":{"linearDamping":$})", 0, 100},
      {R"("dish":{"width":$})", 20, 5000},
      {R"("dish":{"wallThickness":$})", 0.1, 100},
      {R"("amoebas":[{"radius":$}],"dish":{"width":200,"height":200})", 3, 60},
      {R"("amoebas":[{"speed":$}])", 0, 50},
      {R"("dish":{"width":5000,"height":5000},"amoebas":[{"radius":20,"chain":{"linkRadius":$,"linkSpacing":0.1,"maxStretch":1},"cytoplasm":{"particleRadius":0.1}}])", 0.1, 5, {true, false}},
      {R"("dish":{"width":5000,"height":5000},"amoebas":[{"radius":20,"chain":{"linkRadius":$,"linkSpacing":5,"maxStretch":1},"cytoplasm":{"particleRadius":0.1}}])", 0.1, 5, {false, true}},
      {R"("dish":{"width":5000,"height":5000},"amoebas":[{"radius":10,"chain":{"linkRadius":0.1,"linkSpacing":$},"cytoplasm":{"particleRadius":0.1}}])", 0.05, 10, {true, false}},
      {R"("dish":{"width":5000,"height":5000},"amoebas":[{"radius":40,"chain":{"linkRadius":5,"linkSpacing":1,"maxStretch":$}}])", 1, 3},
      {R"("amoebas":[{"radius":3,"cytoplasm":{"particleRadius":$}}])", 0.05, 3, {true, false}},
      {R"("dish":{"width":5000,"height":5000},"amoebas":[{"radius":60,"chain":{"linkRadius":3},"cytoplasm":{"particleRadius":$}}])", 0.05, 3, {false, true}},
      {R"("amoebas":[{"cytoplasm":{"fill":$}}])", 0.05, 1.2},
      {R"("amoebas":[{"partition":{"front":$}}])", 0.02, 0.5},
      {R"("platelets":[{"count":1,"satelliteRadius":$,"kernelRadius":0.5,"radius":[12,12]}],"dish":{"width":300,"height":300})", 0.05, 5},
      {R"("platelets":[{"count":1,"satellites":$}])", 6, 64},
      {R"("platelets":[{"count":1,"interlayer":$}])", 0.1, 0.95},
      {R"("agar":[{"count":1,"radius":$}])", 0.1, 5},
      {R"("rigidCells":[{"count":1,"length":[40,40],"satelliteRadius":$,"satelliteSpacing":0.05}],"dish":{"width":300,"height":300})", 0.05, 5, {true, false}},
      {R"("rigidCells":[{"count":1,"length":[40,40],"aspect":1,"satelliteRadius":$,"satelliteSpacing":9.9}],"dish":{"width":300,"height":300})", 0.05, 5, {false, true}},
      {R"("rigidCells":[{"count":1,"length":[20,20],"satelliteRadius":0.3,"satelliteSpacing":0.5,"aspect":$}])", 0.2, 1},
      {R"("absorption":{"agarGateTime":$})", 0.05, 10},
      {R"("absorption":{"fit":$})", 0.02, 0.9},
  };
  auto with = [](const std::string& t, double v) {
    char buf[32];
    snprintf(buf, sizeof buf, "%.17g", v);
    std::string s = t;
    s.replace(s.find('$'), 1, buf);
    return s;
  };
  for (const Bound& b : bounds) {
    for (int end = 0; end < 2; ++end) {
      if (!b.ends[end]) continue;
      const double v = end ? b.hi : b.lo;
      const std::string text = scene(with(b.path, v));
      SceneResult r = parseScene(text.data(), uint32_t(text.size()));
      EXPECT_TRUE(r.ok) << with(b.path, v) << ": " << r.error;
    }
    const double below = b.lo - std::max(1e-3, std::fabs(b.lo) * 1e-3), above = b.hi + std::max(1e-3, b.hi * 1e-3);
    for (int end = 0; end < 2; ++end) {
      if (!b.ends[end]) continue;
      const double v = end ? above : below;
      const std::string text = scene(with(b.path, v));
      SceneResult r = parseScene(text.data(), uint32_t(text.size()));
      EXPECT_FALSE(r.ok) << with(b.path, v);
    }
  }
}

TEST(Handles, ASlotIsRetiredWhenItsGenerationsAreUsedUp) {
  const std::string tiny = scene(R"("dish":{"width":20,"height":20})");
  const int32_t first = create(tiny);
  ASSERT_GT(first, 0);
  const int32_t slot = first & 0xffff;
  phago_world_destroy(first);
  int32_t last = first;
  for (int i = (first >> 16) + 1; i <= 0x7fff; ++i) {
    last = create(tiny);
    ASSERT_EQ(last & 0xffff, slot) << "generation " << i;
    phago_world_destroy(last);
  }
  EXPECT_EQ(last >> 16, 0x7fff);
  const int32_t next = create(tiny);
  EXPECT_NE(next & 0xffff, slot) << "the used-up slot must not be reused";
  EXPECT_EQ(phago_world_destroy(first), PHAGO_E_UNKNOWN_HANDLE);
  EXPECT_EQ(phago_world_destroy(last), PHAGO_E_UNKNOWN_HANDLE);
  EXPECT_EQ(phago_world_destroy(slot | (1 << 16)), PHAGO_E_UNKNOWN_HANDLE) << "handle 65537 never names a new world";
  phago_world_destroy(next);
}
