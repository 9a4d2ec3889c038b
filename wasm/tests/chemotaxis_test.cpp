// Chemotaxis of an amoeboid cell (issue 17): it compares the attractant across its links and
// crawls up the gradient. The chemotactic index is displacement along the gradient / path length.
#include <cmath>

#include "chemotaxis.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

// A dish with one AI amoeba that senses attractant 0; the field neither diffuses nor decays, so
// the test's field stays as set.
std::string assayScene(int x = -60) {
  return R"({"format":"phago-scene","version":1,"dish":{"width":200,"height":120},
    "chemistry":{"cellSize":2,"diffusion":0,"decay":0},
    "amoebas":[{"x":)" + std::to_string(x) + R"(,"y":0,"radius":9,"speed":4,"chemotaxis":{"attractant":0,"sensitivity":0.02}}]})";
}

void setField(ChemicalField& f, float base, b2Vec2 slope) {
  for (int j = 0; j < f.rows(); ++j)
    for (int i = 0; i < f.columns(); ++i) f.value(0, i, j) = base + b2Dot(slope, f.cellCentre(i, j));
}

// Chemotactic index along `along` over `seconds` of the world's own AI.
float chemotacticIndex(World& w, b2Vec2 along, float seconds) {
  const Amoeba& a = *w.amoebas()[0];
  const b2Vec2 start = a.centroid();
  b2Vec2 last = start;
  float path = 0;
  for (int s = 0; s < int(seconds / w.timeStep()); ++s) {
    w.step(1);
    path += (a.centroid() - last).Length();
    last = a.centroid();
  }
  return path > 1e-3f ? b2Dot(last - start, along) / path : 0;
}

} // namespace

TEST(Chemotaxis, DirectionPointsUpAGradientOfAFewPerCentAcrossTheCell) {
  auto w = makeWorld(assayScene());
  ChemicalField& f = *w->chemistry();
  const Amoeba& a = *w->amoebas()[0];
  const b2Vec2 up(0.6f, -0.8f);
  setField(f, 200, 0.5f * up); // 9 units across an 18-unit cell at about 200: 4.5 %
  const b2Vec2 d = chemotaxisDirection(a, f, 0, 0.02f);
  EXPECT_NEAR(d.Length(), 1, 1e-5f);
  EXPECT_GT(b2Dot(d, up), 0.999f);
  EXPECT_EQ(chemotaxisDirection(a, f, 0, 0.06f), b2Vec2_zero) << "below the cell's sensitivity";
  setField(f, 50, b2Vec2(0, 0));
  EXPECT_EQ(chemotaxisDirection(a, f, 0, 0.02f), b2Vec2_zero) << "a uniform field has no direction";
  setField(f, 0, b2Vec2(0, 0));
  EXPECT_EQ(chemotaxisDirection(a, f, 0, 0.02f), b2Vec2_zero) << "no attractant, no signal";
}

TEST(Chemotaxis, InALinearGradientTheChemotacticIndexIsAtLeast0_8) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    auto w = makeWorld(assayScene(), seed);
    setField(*w->chemistry(), 100, b2Vec2(0.2f, 0)); // 3 to 4.5 % across the cell
    const float ci = chemotacticIndex(*w, b2Vec2(1, 0), 25);
    std::printf("seed %u: chemotactic index %.3f with the gradient on\n", seed, double(ci));
    EXPECT_GE(ci, 0.8f) << "seed " << seed;
  }
}

TEST(Chemotaxis, WithTheGradientOffTheChemotacticIndexIsNearZero) {
  // The same AI cells in a uniform field sense nothing and wander: no net drift along x (they
  // start at the dish's centre, so the wandering's goals lie on either side alike).
  float sum = 0;
  const int seeds = 6;
  for (uint32_t seed = 1; seed <= uint32_t(seeds); ++seed) {
    auto w = makeWorld(assayScene(0), seed);
    setField(*w->chemistry(), 100, b2Vec2(0, 0));
    const float ci = chemotacticIndex(*w, b2Vec2(1, 0), 20);
    std::printf("seed %u: chemotactic index %.3f with the gradient off\n", seed, double(ci));
    sum += ci;
  }
  EXPECT_LT(std::fabs(sum / float(seeds)), 0.25f);
}
