// The chemical field (issue 17): built only when a scene asks, sources, diffusion, decay, sampling.
#include <cmath>

#include "chemical_field.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

SceneResult parse(const std::string& json) { return parseScene(json.data(), uint32_t(json.size())); }

std::string dishWith(const std::string& chemistry) {
  return R"({"format":"phago-scene","version":1,"dish":{"width":60,"height":40},"chemistry":)" + chemistry + "}";
}

double total(const ChemicalField& f, int attractant = 0) {
  double sum = 0;
  const size_t n = size_t(f.columns() * f.rows());
  for (size_t i = 0; i < n; ++i) sum += f.values()[size_t(attractant) * n + i];
  return sum * f.cellSize().x * f.cellSize().y;
}

} // namespace

TEST(Chemistry, ScenesWithoutChemistryBuildNoField) {
  for (const char* name : {"demo", "game", "zoo"}) EXPECT_EQ(makeWorld(readScene(name))->chemistry(), nullptr) << name;
}

TEST(Chemistry, GridSpansTheDishInWholeCellsNoWiderThanTheSetting) {
  auto w = makeWorld(dishWith(R"({"cellSize":1.5,"attractants":2})"));
  const ChemicalField* f = w->chemistry();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->columns(), 40);
  EXPECT_EQ(f->rows(), 27);
  EXPECT_LE(f->cellSize().y, 1.5f);
  EXPECT_FLOAT_EQ(f->cellSize().x * float(f->columns()), 60);
  EXPECT_EQ(f->values().size(), size_t(2 * 40 * 27));
}

TEST(Chemistry, DiffusionWithoutDecayKeepsEveryDepositedAmount) {
  auto w = makeWorld(dishWith(R"({"cellSize":2,"diffusion":6,"decay":0,"sources":[{"x":25,"y":-15,"rate":30}]})"));
  w->step(600); // 10 s: the source adds 300, the walls let nothing out
  EXPECT_NEAR(total(*w->chemistry()), 300.0, 300.0 * 1e-4);
}

TEST(Chemistry, DecayRemovesAtItsRate) {
  auto w = makeWorld(dishWith(R"({"cellSize":2,"diffusion":2,"decay":0.5})"));
  ChemicalField& f = *w->chemistry();
  f.deposit(b2Vec2(0, 0), 100);
  w->step(120); // 2 s at k = 0.5: exp(-1) within the implicit scheme's error
  EXPECT_NEAR(total(f) / 100.0, std::pow(1.0 / (1.0 + 0.5 / 60.0), 120), 1e-4);
  EXPECT_NEAR(total(f) / 100.0, std::exp(-1.0), 0.01);
}

TEST(Chemistry, ASourceMakesAPeakThatTheGradientPointsTo) {
  auto w = makeWorld(dishWith(R"({"cellSize":1,"diffusion":4,"decay":0.2,"sources":[{"x":10,"y":5,"rate":50}]})"));
  w->step(600);
  const ChemicalField& f = *w->chemistry();
  const b2Vec2 source(10, 5);
  EXPECT_GT(f.concentration(source), f.concentration(source + b2Vec2(4, 0)));
  EXPECT_GT(f.concentration(source + b2Vec2(4, 0)), f.concentration(source + b2Vec2(12, 0)));
  for (b2Vec2 at : {b2Vec2(-5, 5), b2Vec2(18, -10), b2Vec2(10, -12), b2Vec2(0, 14)}) {
    b2Vec2 g = f.gradient(at), to = source - at;
    g.Normalize();
    to.Normalize();
    EXPECT_GT(b2Dot(g, to), 0.95f) << at.x << ", " << at.y;
  }
}

TEST(Chemistry, BilinearSamplingAndGradientAreExactOnALinearField) {
  auto w = makeWorld(dishWith(R"({"cellSize":2,"diffusion":0,"decay":0})"));
  ChemicalField& f = *w->chemistry();
  for (int j = 0; j < f.rows(); ++j)
    for (int i = 0; i < f.columns(); ++i) f.value(0, i, j) = 10 + 0.5f * f.cellCentre(i, j).x - 0.25f * f.cellCentre(i, j).y;
  for (b2Vec2 p : {b2Vec2(0.3f, 0.7f), b2Vec2(-20.1f, 11.9f), b2Vec2(17, -13)}) {
    EXPECT_NEAR(f.concentration(p), 10 + 0.5f * p.x - 0.25f * p.y, 1e-4f);
    EXPECT_NEAR(f.gradient(p).x, 0.5f, 1e-4f);
    EXPECT_NEAR(f.gradient(p).y, -0.25f, 1e-4f);
  }
}

TEST(Chemistry, StiffDiffusionIsSubsteppedAndStaysBoundedAndPositive) {
  auto w = makeWorld(dishWith(R"({"cellSize":0.5,"diffusion":200,"decay":0})"));
  ChemicalField& f = *w->chemistry();
  EXPECT_GT(f.substeps(w->timeStep()), 1);
  f.deposit(b2Vec2(0, 0), 100);
  const float peak = *std::max_element(f.values().begin(), f.values().end());
  w->step(30);
  for (float c : f.values()) {
    ASSERT_GE(c, 0.0f);
    ASSERT_LE(c, peak);
  }
  EXPECT_NEAR(total(f), 100.0, 1e-3 * 100);
}

TEST(Chemistry, ASinkRemovesDownToZeroNeverBelow) {
  auto w = makeWorld(dishWith(R"({"cellSize":2,"diffusion":1,"decay":0,"sources":[{"x":0,"y":0,"rate":-50}]})"));
  w->chemistry()->deposit(b2Vec2(0, 0), 10);
  w->step(120);
  for (float c : w->chemistry()->values()) ASSERT_GE(c, 0.0f);
  EXPECT_LT(w->chemistry()->concentration(b2Vec2(0, 0)), 1e-3f);
}

TEST(Chemistry, SameSceneSameFieldBitForBit) {
  const std::string scene = dishWith(R"({"cellSize":1.5,"attractants":2,"diffusion":3,"decay":0.05,
    "sources":[{"x":-20,"y":10,"rate":40},{"x":15,"y":-5,"rate":25,"attractant":1},{"x":0,"y":0,"rate":-5}]})");
  auto a = makeWorld(scene), b = makeWorld(scene);
  a->step(300);
  b->step(300);
  EXPECT_EQ(a->chemistry()->values(), b->chemistry()->values());
  EXPECT_GT(a->chemistry()->concentration(b2Vec2(15, -5), 1), 0.0f);
}

TEST(Chemistry, BadChemistryIsAnErrorNamingTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"cellSize":0})", "scene: chemistry.cellSize: must be between 0.25 and 50"},
      {R"({"smell":1})", "scene: chemistry.smell: unknown field"},
      {R"({"attractants":5})", "scene: chemistry.attractants: must be an integer between 1 and 4"},
      {R"({"sources":[{"x":0,"y":0,"attractant":1}]})",
       "scene: chemistry.sources[0].attractant: names attractant 1 but chemistry has 1"},
      {R"({"sources":{}})", "scene: chemistry.sources: must be an array"},
  };
  for (const auto& c : cases) {
    SceneResult r = parse(dishWith(c.first));
    EXPECT_FALSE(r.ok) << c.first;
    EXPECT_EQ(r.error, c.second);
  }
  SceneResult big = parse(R"({"format":"phago-scene","version":1,"dish":{"width":5000,"height":5000},
    "chemistry":{"cellSize":0.5}})");
  EXPECT_FALSE(big.ok);
  EXPECT_TRUE(big.limit) << big.error;
}
