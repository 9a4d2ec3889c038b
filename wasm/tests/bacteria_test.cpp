// Bacteria (issue 17): run and tumble, division on a seeded timer up to the cap, the dish holds
// them, a cell absorbs and consumes them as agar and they are never counted improper or leaked.
#include <cmath>
#include <cstring>

#include "invariants.h"
#include "polygon.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

std::string dish(const std::string& rest) {
  return R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":120},)" + rest + "}";
}

int countEvents(const World& w, EventType type, ObjectKind kind) {
  int n = 0;
  for (const Event& e : w.events()) n += e.type == type && e.kind == kind;
  return n;
}

bool insideDish(const World& w, b2Vec2 p) {
  return p.x >= w.dish().min.x && p.y >= w.dish().min.y && p.x <= w.dish().max.x && p.y <= w.dish().max.y;
}

} // namespace

TEST(Bacteria, PopulationDoublesOnTheTimerUntilTheCapNeverPast) {
  auto w = makeWorld(dish(R"("bacteria":[{"count":4,"cap":30,"division":[5,5]}])"));
  const int perSecond = int(std::lround(1 / w->timeStep()));
  size_t most = 0;
  auto runTo = [&](float seconds) {
    while (w->time() < seconds - 1e-4) {
      w->step(1);
      most = std::max(most, w->bacteria().size());
    }
  };
  EXPECT_EQ(w->bacteria().size(), 4u);
  runTo(4.5f);
  EXPECT_EQ(w->bacteria().size(), 4u) << "before the first timer runs out";
  runTo(5.5f);
  EXPECT_EQ(w->bacteria().size(), 8u);
  runTo(10.5f);
  EXPECT_EQ(w->bacteria().size(), 16u);
  runTo(15.5f);
  EXPECT_EQ(w->bacteria().size(), 30u) << "16 would become 32: the cap stops it at 30";
  runTo(40);
  EXPECT_EQ(most, 30u) << "never past the cap";
  EXPECT_EQ(w->bacteria().size(), 30u);
  EXPECT_GT(perSecond, 0);
  EXPECT_FALSE(checkInvariants(*w).has_value());
}

TEST(Bacteria, TheyRunAndTumbleAtTheirSpeed) {
  auto w = makeWorld(dish(R"("bacteria":[{"count":20,"cap":20,"speed":3,"runTime":1.5}])"));
  std::vector<b2Vec2> start;
  for (const auto& b : w->bacteria()) start.push_back(b->position());
  int tumbling = 0, steps = 0;
  float speed = 0;
  for (int s = 0; s < 600; ++s) {
    w->step(1);
    for (const auto& b : w->bacteria()) {
      tumbling += b->tumbling();
      if (!b->tumbling()) speed += b->body()->GetLinearVelocity().Length(), ++steps;
    }
  }
  const float tumbleShare = float(tumbling) / float(600 * 20);
  std::printf("mean speed while running %.2f units/s; share of time tumbling %.3f\n", double(speed / float(steps)),
              double(tumbleShare));
  // Runs of 1.5 s on average and tumbles of 0.3 s: about 0.3 / 1.8 of the time tumbling.
  EXPECT_NEAR(tumbleShare, 0.3f / 1.8f, 0.06f);
  float moved = 0;
  for (size_t i = 0; i < start.size(); ++i) moved += (w->bacteria()[i]->position() - start[i]).Length();
  EXPECT_GT(moved / float(start.size()), 3.0f);

  // A run that has lasted a while is at the swimming speed: thrust balances the fluid's drag.
  auto steady = makeWorld(dish(R"("bacteria":[{"count":20,"cap":20,"speed":3,"runTime":600}])"));
  steady->step(90);
  float v = 0;
  for (const auto& b : steady->bacteria()) v += b2Dot(b->body()->GetLinearVelocity(), b->axis());
  std::printf("speed along the axis after 1.5 s of running: %.2f units/s\n", double(v / 20));
  EXPECT_NEAR(v / 20, 3.0f, 0.3f);
}

TEST(Bacteria, RunAndTumbleClimbsAGradientByComparingOverTime) {
  // A linear gradient of attractant 0 along x that neither diffuses nor decays; bacteria that sense
  // it drift up it, the same bacteria that do not sense it do not.
  auto drift = [](int senses) {
    auto w = makeWorld(dish(R"("chemistry":{"cellSize":2,"diffusion":0,"decay":0},
      "bacteria":[{"count":40,"cap":40,"release":0,"chemotaxis":0.9,"senses":)" +
                            std::to_string(senses) + "}]"));
    ChemicalField& f = *w->chemistry();
    for (int j = 0; j < f.rows(); ++j)
      for (int i = 0; i < f.columns(); ++i) f.value(0, i, j) = 100 + f.cellCentre(i, j).x;
    float x0 = 0, x1 = 0;
    for (const auto& b : w->bacteria()) x0 += b->position().x;
    w->step(1200);
    for (const auto& b : w->bacteria()) x1 += b->position().x;
    return (x1 - x0) / float(w->bacteria().size());
  };
  const float sensing = drift(0), blind = drift(-1);
  std::printf("mean drift along the gradient in 20 s: %.1f sensing, %.1f not sensing\n", double(sensing), double(blind));
  EXPECT_GT(sensing, 8.0f);
  EXPECT_LT(std::fabs(blind), 0.5f * sensing);
}

TEST(Bacteria, NoneEscapeTheDishWhileCellsCrawlThroughThem) {
  auto w = makeWorld(readScene("bacteria"), 3);
  Rng rng(9);
  b2Vec2 goal(0, 0);
  for (int s = 0; s < 60 * 60; ++s) {
    if (s % 240 == 0) {
      const float x = rng.uniform(-70, 70);
      goal.Set(x, rng.uniform(-45, 45));
    }
    w->setInput(goal, PHAGO_BUTTON_MOVE | (s % 600 > 400 ? PHAGO_BUTTON_CONSUME : 0));
    w->step(1);
    for (const auto& b : w->bacteria())
      ASSERT_TRUE(insideDish(*w, b->position())) << "bacterium " << b->id() << " at step " << s;
    if (s % 30 == 0) {
      const auto v = checkInvariants(*w);
      ASSERT_FALSE(v.has_value()) << describe(*v) << " at step " << s;
    }
  }
  EXPECT_GT(w->bacteria().size(), 0u);
}

TEST(Bacteria, ACellAbsorbsThemAsAgarTheyWriggleInsideAndAreNeverImproperOrLeaked) {
  // Three slow bacteria in the player's path; it crawls over them, holds them, then digests them.
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":80},
    "amoebas":[{"x":-30,"y":0,"radius":9,"player":true,"speed":4}],
    "bacteria":[{"at":[[-16,0],[-12,1.5],[-12,-1.5]],"cap":3,"division":[1000,1000],"speed":0.4}]})");
  const Amoeba& cell = *w->player();
  int absorbed = 0;
  for (int s = 0; s < 60 * 8 && absorbed < 3; ++s) {
    w->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE);
    w->step(1);
    absorbed += countEvents(*w, EventType::Absorbed, ObjectKind::Bacterium);
  }
  ASSERT_EQ(absorbed, 3);
  // Held inside while the cell rests: they keep swimming (wriggle) and stay in.
  std::vector<b2Vec2> at;
  for (const auto& b : w->bacteria()) at.push_back(b->position());
  float moved = 0;
  for (int s = 0; s < 60 * 4; ++s) {
    w->setInput(cell.centroid(), 0);
    w->step(1);
    for (const auto& b : w->bacteria()) {
      ASSERT_EQ(b->stage, Stage::Absorbed);
      ASSERT_TRUE(pointInPolygon(cell.outline().data(), cell.outline().size(), b->position()));
    }
    ASSERT_EQ(w->absorption().improperEntries(), 0u);
    ASSERT_EQ(w->particlesOutside(), 0u);
    ASSERT_FALSE(checkInvariants(*w).has_value());
  }
  for (size_t i = 0; i < at.size(); ++i) moved += (w->bacteria()[i]->position() - at[i]).Length();
  EXPECT_GT(moved, 0.5f) << "they wriggle inside";
  const float area = cell.area();
  int consumed = 0;
  for (int s = 0; s < 60 * 6 && consumed < 3; ++s) {
    w->setInput(cell.centroid(), PHAGO_BUTTON_CONSUME);
    w->step(1);
    consumed += countEvents(*w, EventType::Consumed, ObjectKind::Bacterium);
    ASSERT_EQ(w->absorption().improperEntries(), 0u);
  }
  EXPECT_EQ(consumed, 3);
  EXPECT_TRUE(w->bacteria().empty());
  for (int s = 0; s < 120; ++s) w->step(1); // growth adds the particles a few a step
  EXPECT_GT(cell.area(), area);
  EXPECT_EQ(w->particlesOutside(), 0u);
}

TEST(Bacteria, SameSeedAndInputsReplayToTheSameHash) {
  auto run = [](uint32_t seed) {
    auto w = makeWorld(readScene("bacteria"), seed);
    for (int s = 0; s < 900; ++s) {
      w->setInput(b2Vec2(30, float(s % 200) * 0.1f), PHAGO_BUTTON_MOVE | (s > 600 ? PHAGO_BUTTON_CONSUME : 0));
      w->step(1);
    }
    return w->state();
  };
  const auto a = run(4), b = run(4), c = run(5);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[layout::header::kHash], b[layout::header::kHash]);
  EXPECT_NE(a[layout::header::kHash], c[layout::header::kHash]);
}

TEST(Bacteria, StateBufferListsThemAndTheFieldAndScenesWithoutThemStayAsBefore) {
  auto w = makeWorld(readScene("bacteria"), 2);
  w->step(120);
  const auto& s = w->state();
  const uint32_t* bact = &s[layout::kSectionTable + uint32_t(layout::Section::Bacteria) * layout::kTableEntryWords];
  const uint32_t* chem = &s[layout::kSectionTable + uint32_t(layout::Section::Chemistry) * layout::kTableEntryWords];
  ASSERT_EQ(bact[layout::table::kCount], w->bacteria().size());
  EXPECT_EQ(bact[layout::table::kStride], layout::kBacteriumStride);
  const ChemicalField& f = *w->chemistry();
  EXPECT_EQ(s[layout::header::kChemistryColumns], uint32_t(f.columns()));
  EXPECT_EQ(s[layout::header::kChemistryRows], uint32_t(f.rows()));
  ASSERT_EQ(chem[layout::table::kCount], f.values().size());
  float player;
  std::memcpy(&player, &s[layout::header::kPlayerConcentration], 4);
  EXPECT_EQ(player, f.concentration(w->player()->centroid()));
  EXPECT_GT(player, 0.0f) << "the bacteria's signal has reached the player";
  for (size_t i = 0; i < w->bacteria().size(); ++i) {
    const uint32_t* r = &s[bact[layout::table::kOffset] + i * layout::kBacteriumStride];
    float x;
    std::memcpy(&x, &r[layout::bacterium::kX], 4);
    EXPECT_EQ(r[layout::bacterium::kId], w->bacteria()[i]->id());
    EXPECT_EQ(x, w->bacteria()[i]->position().x);
  }
  auto demo = makeWorld(readScene("demo"));
  const auto& d = demo->state();
  for (layout::Section k : {layout::Section::Bacteria, layout::Section::Chemistry}) {
    const uint32_t* e = &d[layout::kSectionTable + uint32_t(k) * layout::kTableEntryWords];
    EXPECT_EQ(e[layout::table::kCount], 0u);
    EXPECT_EQ(e[layout::table::kStride], 0u) << "as the reserved entry it was";
  }
  EXPECT_EQ(d[layout::header::kChemistryColumns], 0u);
}

TEST(Bacteria, BadBacteriaAreAnErrorNamingTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"("bacteria":[{"count":5,"cap":4}])", "scene: bacteria[0].cap: must be at least the starting count"},
      {R"("bacteria":[{"width":3}])", "scene: bacteria[0].width: must not exceed length (a rod, not a disc)"},
      {R"("bacteria":[{"segments":1,"length":3}])",
       "scene: bacteria[0].segments: too few for the length: neighbouring circles must overlap"},
      {R"("bacteria":[{"senses":0}])", "scene: bacteria[0].senses: needs a \"chemistry\" object"},
      {R"("bacteria":[{"tail":1}])", "scene: bacteria[0].tail: unknown field"},
      {R"("amoebas":[{"chemotaxis":{"attractant":2}}],"chemistry":{})",
       "scene: amoebas[0].chemotaxis.attractant: names attractant 2 but chemistry has 1"},
  };
  for (const auto& c : cases) {
    const std::string json = dish(c.first);
    SceneResult r = parseScene(json.data(), uint32_t(json.size()));
    EXPECT_FALSE(r.ok) << c.first;
    EXPECT_EQ(r.error, c.second);
  }
}
