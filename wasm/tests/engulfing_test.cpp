// Issue 17: rival amoebas hunt, and amoebas engulf amoebas (contact, timer, pulled in, shrunk),
// on the real core with every invariant checked every step.
#include "collision.h"
#include "invariants.h"
#include "polygon.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

// A bare dish with the given amoebas and extra top-level fields.
std::string dish(const std::string& amoebas, const std::string& extra = "") {
  return R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":90},"amoebas":[)" + amoebas + "]" +
         extra + "}";
}

std::string cell(float x, float y, float radius, const char* role, float speed = 4) {
  return R"({"x":)" + std::to_string(x) + R"(,"y":)" + std::to_string(y) + R"(,"radius":)" + std::to_string(radius) +
         R"(,"speed":)" + std::to_string(speed) + "," + role + "}";
}

bool inside(const Amoeba& a, b2Vec2 p) { return pointInPolygon(a.outline().data(), a.outline().size(), p); }

const Amoeba* byId(const World& w, uint32_t id) { return w.population().amoeba(id); }

struct Seen {
  int started = 0, engulfed = 0, failed = 0, consumed = 0;
  uint32_t lastPrey = 0, lastCell = 0;
};

// Steps with the player's input fixed, checking the invariants every step; stops when `done`.
template <typename Done>
bool run(World& w, float seconds, Seen& seen, Done done, b2Vec2 goal = {0, 0}, uint32_t buttons = 0) {
  const int steps = int(seconds / w.scene().physics.timeStep);
  for (int i = 0; i < steps; ++i) {
    w.setInput(goal, buttons);
    w.step(1);
    if (auto v = checkInvariants(w)) {
      ADD_FAILURE() << "step " << i << ": " << describe(*v);
      return false;
    }
    for (const Event& e : w.events()) {
      if (e.kind != ObjectKind::Amoeba) continue;
      seen.started += e.type == EventType::EngulfingStarted;
      seen.engulfed += e.type == EventType::Engulfed;
      seen.failed += e.type == EventType::EngulfingFailed;
      seen.consumed += e.type == EventType::Consumed;
      seen.lastPrey = e.subject;
      seen.lastCell = e.cell;
    }
    if (done()) return true;
  }
  return false;
}

} // namespace

TEST(RivalEngulfing, ARivalBigEnoughHuntsAndEngulfsThePlayer) {
  // The player is big enough (over `fit` of the rival's area) to be shrunk as it is pulled in.
  auto w = makeWorld(dish(cell(-25, 0, 13, R"("rival":true)") + "," + cell(7, 0, 7, R"("player":true)", 0)));
  const Amoeba& player = *w->player();
  const Amoeba& rival = *w->amoebas()[0];
  ASSERT_GE(rival.area(), w->scene().absorption.ratio * player.area());
  ASSERT_GT(player.area(), w->scene().absorption.fit * rival.area());
  Seen seen;
  ASSERT_TRUE(run(*w, 20, seen, [&] { return player.stage == Stage::Absorbed; }, player.centroid()));
  EXPECT_EQ(seen.started, 1);
  EXPECT_EQ(seen.engulfed, 1);
  EXPECT_EQ(seen.lastPrey, player.id());
  EXPECT_EQ(seen.lastCell, rival.id());
  EXPECT_EQ(player.owner, rival.id());
  EXPECT_LT(player.scale(), 1.0f) << "shrunk as it was pulled in";
  for (const b2Vec2& v : player.outline()) EXPECT_TRUE(inside(rival, v));
  EXPECT_FALSE(rival.frozen) << "the rival moves on once it has engulfed";
  // The player stays inside (it is never digested: its round is over).
  ASSERT_FALSE(run(*w, 5, seen, [] { return false; }));
  EXPECT_TRUE(inside(rival, player.centroid()));
  EXPECT_EQ(w->particlesOutside(), 0u);
}

TEST(RivalEngulfing, ARivalTooSmallPushesThePlayerButNeverEngulfsIt) {
  auto w = makeWorld(dish(cell(-22, 0, 9, R"("rival":true)") + "," + cell(0, 0, 7, R"("player":true)", 0)));
  const Amoeba& player = *w->player();
  const Amoeba& rival = *w->amoebas()[0];
  ASSERT_LT(rival.area(), w->scene().absorption.ratio * player.area());
  Seen seen;
  run(*w, 12, seen, [] { return false; }, player.centroid());
  EXPECT_EQ(seen.started, 0);
  EXPECT_EQ(player.stage, Stage::Free);
  // It did not hunt the player either: nothing it could eat is in sight, so it wandered.
  EXPECT_FALSE(w->absorption().canEngulf(w->population(), rival, player));
}

TEST(RivalEngulfing, ThePlayerEngulfsASmallRivalAndDigestsItForGrowth) {
  // The rival cannot move (speed 0), so the test is the engulfing, not the chase.
  auto w = makeWorld(dish(cell(-25, 0, 13, R"("player":true)") + "," + cell(2, 0, 5, R"("rival":true)", 0)));
  const Amoeba& player = *w->player();
  const uint32_t rivalId = w->amoebas()[1]->id();
  const Amoeba& rival = *w->amoebas()[1];
  const float before = player.area(), rivalArea = rival.area();
  Seen seen;
  ASSERT_TRUE(run(*w, 20, seen, [&] { return rival.stage == Stage::Absorbed; }, b2Vec2(6, 0), PHAGO_BUTTON_MOVE));
  EXPECT_EQ(seen.engulfed, 1);
  EXPECT_EQ(seen.lastCell, player.id());
  // Holding consume digests it: gone, and the player grew by its full-size area.
  ASSERT_TRUE(run(*w, 5, seen, [&] { return byId(*w, rivalId) == nullptr; }, player.centroid(), PHAGO_BUTTON_CONSUME));
  EXPECT_EQ(seen.consumed, 1);
  ASSERT_FALSE(run(*w, 3, seen, [] { return false; }, player.centroid()));
  EXPECT_NEAR(player.area(), before + w->scene().absorption.growth * rivalArea, 0.1f * rivalArea);
}

TEST(RivalEngulfing, RivalsEngulfAndDigestEachOther) {
  auto w = makeWorld(dish(cell(-25, 0, 13, R"("rival":true)") + "," + cell(2, 0, 5, R"("rival":true)", 0) + "," +
                          cell(45, 30, 5, R"("player":true)", 0)));
  const uint32_t big = w->amoebas()[0]->id(), small = w->amoebas()[1]->id();
  Seen seen;
  ASSERT_TRUE(run(*w, 25, seen, [&] { return byId(*w, small) == nullptr; }, w->player()->centroid()));
  EXPECT_EQ(seen.engulfed, 1);
  EXPECT_EQ(seen.consumed, 1) << "a rival digests what it holds on its own";
  EXPECT_EQ(seen.lastCell, big);
}

TEST(RivalEngulfing, ThePlayerCannotBeARival) {
  const std::string text = dish(cell(0, 0, 9, R"("player":true,"rival":true)"));
  SceneResult r = parseScene(text.data(), uint32_t(text.size()));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("amoebas"), std::string::npos) << r.error;
}

TEST(RivalEngulfing, SameSeedSameHuntSameHash) {
  const std::string text = readScene("survival");
  auto hashAfter = [&](uint32_t seed) {
    auto w = makeWorld(text, seed);
    for (int i = 0; i < 300; ++i) {
      w->setInput(b2Vec2(float(i % 50), 10), PHAGO_BUTTON_MOVE);
      w->step(1);
    }
    return w->state()[layout::header::kHash];
  };
  const uint32_t a = hashAfter(7);
  EXPECT_EQ(a, hashAfter(7));
  EXPECT_NE(a, hashAfter(8)) << "the seed matters";
}

TEST(ParameciumAvoidance, AParameciumFleesACellAboutToAbsorbIt) {
  // The same dish with and without the avoidance reaction: with it, the paramecium ends farther
  // from a player crawling at it.
  auto gap = [](float avoid) {
    auto w = makeWorld(dish(cell(-20, 0, 10, R"("player":true)", 3),
                            R"(,"rigidCells":[{"at":[[0,0]],"length":8,"speed":3}],"hunt":{"avoid":)" +
                                std::to_string(avoid) + "}"));
    float least = 1e9f;
    for (int i = 0; i < 360; ++i) {
      const RigidCell* r = w->rigidCells().empty() ? nullptr : w->rigidCells()[0].get();
      if (!r || r->stage != Stage::Free) return 0.0f;
      w->setInput(r->position(), PHAGO_BUTTON_MOVE);
      w->step(1);
      least = std::fmin(least, (r->position() - w->player()->centroid()).Length());
    }
    return least;
  };
  const float fleeing = gap(12), wandering = gap(0);
  EXPECT_GT(fleeing, wandering);
  EXPECT_GT(fleeing, 0.0f) << "it was never taken";
}

TEST(RivalEngulfing, ACellEngulfsOneAmoebaAtATime) {
  // A second amoeba, pulled toward the centroid where the first rode, was pressed into it, failed,
  // started again, and was squeezed until its cytoplasm leaked (survival soak). The player holding
  // one rival undigested pushes on into a second without taking it; once it digests the first, it does.
  auto w = makeWorld(dish(cell(-26, 0, 16, R"("player":true)") + "," + cell(1, 0, 5, R"("rival":true)", 0) + "," +
                          cell(15, 0, 5, R"("rival":true)", 0)));
  const uint32_t player = w->player()->id();
  int taken = 0;
  auto play = [&](float seconds, uint32_t buttons) {
    for (int i = 0; i < int(seconds / w->timeStep()); ++i) {
      w->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE | buttons);
      w->step(1);
      if (auto v = checkInvariants(*w)) return ::testing::AssertionFailure() << "step " << i << ": " << describe(*v);
      int held = 0;
      for (const auto& a : w->amoebas()) held += a->owner == player && a->stage != Stage::Free;
      if (held > 1) return ::testing::AssertionFailure() << held << " held at step " << i;
      for (const Event& e : w->events()) taken += e.type == EventType::Engulfed && e.cell == player;
    }
    return ::testing::AssertionSuccess();
  };
  ASSERT_TRUE(play(20, 0));
  EXPECT_EQ(taken, 1) << "the second is pushed along, not taken";
  ASSERT_TRUE(play(20, PHAGO_BUTTON_CONSUME));
  EXPECT_EQ(taken, 2);
}

TEST(RivalEngulfing, ADaughterOfThePlayerEngulfedIsLostAndDigested) {
  // With split cells an engulfing costs the cell that was lost: the rival digests it as it would a
  // rival and hunts on (kept whole it held its captor for good). The player's first cell is never
  // digested: its engulfing ends the round.
  auto w = makeWorld(dish(cell(-34, 0, 17, R"("rival":true)", 3) + "," + cell(0, 0, 11, R"("player":true)", 0)));
  const uint32_t first = w->player()->id();
  w->setInput(b2Vec2(-30, 0), PHAGO_BUTTON_SPLIT);
  w->step(1);
  std::vector<uint32_t> engulfed, consumed;
  for (int i = 0; i < int(40 / w->timeStep()) && consumed.empty(); ++i) {
    w->setInput(b2Vec2(-30, 0), 0);
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "step " << i << ": " << describe(*v);
    for (const Event& e : w->events()) {
      if (e.kind != ObjectKind::Amoeba) continue;
      if (e.type == EventType::Engulfed) engulfed.push_back(e.subject);
      if (e.type == EventType::Consumed) consumed.push_back(e.subject);
    }
    ASSERT_NE(w->player()->stage, Stage::Absorbed) << "the first cell was taken: the scene no longer tests a daughter";
  }
  ASSERT_EQ(engulfed.size(), 1u);
  EXPECT_NE(engulfed[0], first);
  ASSERT_EQ(consumed.size(), 1u) << "the daughter was never digested";
  EXPECT_EQ(consumed[0], engulfed[0]);
  EXPECT_EQ(w->population().amoeba(engulfed[0]), nullptr);
  EXPECT_EQ(w->player()->stage, Stage::Free);
}

TEST(RivalEngulfing, WhatAnEngulfedAmoebaHoldsGoesInAndShrinksWithIt) {
  // A small rival swallows a paramecium, then a big one engulfs and digests the small one (the
  // 30-minute survival soak: a daughter of the player holding a paramecium). The paramecium was
  // held back at the captor's chain, so the small rival stayed across it, and kept at its size it
  // filled the small rival as it was digested: its links were forced past their caps. Digestion
  // is slowed so the small rival still holds the paramecium when it is taken.
  auto w = makeWorld(dish(cell(-32, 0, 16, R"("rival":true)", 3) + "," +
                              cell(5, 0, 7, R"("rival":true,"chain":{"maxStretch":1.15})", 3) + "," +
                              cell(50, 35, 5, R"("player":true)", 0),
                          R"(,"rigidCells":[{"at":[[21,0]],"length":11,"speed":0}],"absorption":{"consumeTime":30})"));
  const uint32_t big = w->amoebas()[0]->id(), small = w->amoebas()[1]->id();
  const uint32_t paramecium = w->rigidCells()[0]->id();
  const RigidCell* held = nullptr;
  float relative = 0; // the paramecium's scale over the small rival's, once the small one is taken
  for (int i = 0; i < int(60 / w->timeStep()) && byId(*w, small); ++i) {
    w->setInput(w->player()->centroid(), 0);
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "step " << i << ": " << describe(*v);
    const Amoeba* prey = byId(*w, small);
    held = w->population().rigidCell(paramecium);
    if (!prey || !held || prey->stage < Stage::Absorbed) continue;
    ASSERT_EQ(held->owner, small) << "the small rival had not swallowed the paramecium when it was taken";
    if (relative == 0) relative = held->scale() / prey->scale();
    EXPECT_NEAR(held->scale() / prey->scale(), relative, 1e-3f);
  }
  ASSERT_EQ(byId(*w, small), nullptr) << "the small rival was never digested";
  ASSERT_GT(relative, 0) << "the small rival was never engulfed holding the paramecium";
  // What it held is its captor's now.
  held = w->population().rigidCell(paramecium);
  if (held) {
    EXPECT_EQ(held->owner, big);
  }
}

TEST(RivalEngulfing, ACellDividingIsNotEngulfedUntilItsFurrowCloses) {
  // The player splits as a rival big enough to engulf it touches it. Taken while its furrow was
  // open, the cell divided while being pulled in: the daughter came free across the rival's chain,
  // its links past their caps (survival soak, medium). The rival waits until the furrow closes.
  auto w = makeWorld(dish(cell(-28, 0, 17, R"("rival":true)", 3) + "," + cell(0, 0, 9, R"("player":true)", 0)));
  ASSERT_GE(w->amoebas()[0]->area(), w->scene().absorption.ratio * w->player()->area());
  w->setInput(b2Vec2(-30, 0), PHAGO_BUTTON_SPLIT);
  w->step(1);
  ASSERT_TRUE(w->player()->remodelling) << "no furrow: the scene no longer tests a dividing cell";
  int started = 0;
  for (int i = 0; i < int(8 / w->timeStep()); ++i) {
    w->setInput(b2Vec2(-30, 0), 0);
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "step " << i << ": " << describe(*v);
    for (const Event& e : w->events()) {
      if (e.type != EventType::EngulfingStarted) continue;
      ++started;
      EXPECT_FALSE(byId(*w, e.subject)->remodelling) << "taken with its furrow open at step " << i;
    }
  }
  EXPECT_GT(started, 0) << "the rival never engulfed: the scene no longer tests the wait";
}

TEST(RivalEngulfing, APreyIsTakenWhereItFitsNotIntoItsCaptorsWaist) {
  // Survival soak, low: a rival in two lobes, its waist pinched between two anchored red cells,
  // engulfed a smaller rival and pulled it toward its centroid, which lay in the waist. The prey
  // pressed the captor's cytoplasm against its own chain there and a particle was squeezed out
  // across it. Two discs pinch the player's waist narrower than a resting rival; the rival it then
  // engulfs is taken into the lobe beside it, wholly inside and clear of the chain.
  auto w = makeWorld(dish(cell(0, 0, 16, R"("player":true)", 4) + "," + cell(-23, 0, 5, R"("rival":true)", 0)));
  Amoeba& player = *w->player();
  const uint32_t preyId = w->amoebas()[1]->id();
  const float discRadius = 6, waist = 4; // the waist: the chain's half-width between the discs, link centre to centre
  const float stop = waist + player.linkRadius() + discRadius;
  b2Body* discs[2];
  for (int k = 0; k < 2; ++k) {
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position.Set(0, k ? 24.0f : -24.0f);
    discs[k] = w->box2d().CreateBody(&def);
    tag(discs[k], Kind::Wall, 0);
    b2CircleShape shape;
    shape.m_radius = discRadius;
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.filter.categoryBits = kWall;
    discs[k]->CreateFixture(&fixture);
  }
  Seen seen;
  // The discs close in while the player holds still (its goal on its centroid).
  for (int i = 0; i < int(12 / w->timeStep()); ++i) {
    for (int k = 0; k < 2; ++k)
      discs[k]->SetLinearVelocity(b2Vec2(0, std::fabs(discs[k]->GetPosition().y) > stop ? (k ? -2.0f : 2.0f) : 0.0f));
    w->setInput(player.centroid(), 0);
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "pinching, step " << i << ": " << describe(*v);
  }
  ASSERT_EQ(byId(*w, preyId)->stage, Stage::Free);
  float half = 1e9f; // the chain's nearest link to the centroid
  for (const b2Vec2& v : player.outline()) half = std::fmin(half, (v - player.centroid()).Length());
  ASSERT_LT(half, 5.0f) << "the centroid is not in a waist narrower than the prey";
  bool clearWhenTaken = false;
  b2Vec2 takenAt(0, 0);
  const int steps = int(10 / w->timeStep());
  for (int i = 0; i < steps && !seen.engulfed; ++i) {
    const Amoeba* prey = byId(*w, preyId);
    w->setInput(prey->centroid(), PHAGO_BUTTON_MOVE);
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "step " << i << ": " << describe(*v);
    for (const Event& e : w->events()) {
      if (e.kind != ObjectKind::Amoeba || e.subject != preyId) continue;
      seen.started += e.type == EventType::EngulfingStarted;
      seen.engulfed += e.type == EventType::Engulfed;
      seen.failed += e.type == EventType::EngulfingFailed;
    }
    if (seen.engulfed) {
      clearWhenTaken = !prey->crossing;
      takenAt = prey->centroid();
    }
  }
  ASSERT_EQ(seen.started, 1);
  ASSERT_EQ(seen.engulfed, 1);
  EXPECT_TRUE(clearWhenTaken) << "taken still across its captor's chain";
  EXPECT_LT(takenAt.x, -discRadius) << "taken into the waist or past it, not into the lobe beside it";
}

TEST(RivalEngulfing, AnAmoebaTakenInAcrossItsCaptorsChainPassesOverRedCellsUntilClear) {
  // The player crawls into a red cell and wraps round it to a rival beyond; the rival, pulled in
  // over the red cell, is taken in when its pull times out with part of it still across the
  // player's chain, over the red cell. Felt again there, the red cell held its outer links while
  // it was digested and they were forced past their caps (30-minute survival soak, medium: 1.20x
  // at scale 0.67, then 3.9x). Until it is clear of its captor's chain it passes over red cells,
  // as it did while being pulled in. The fit is raised so it is not shrunk while it is pulled.
  auto w = makeWorld(dish(cell(-25, 0, 16, R"("player":true,"chain":{"maxStretch":1.15})") + "," +
                              cell(21, 0, 8, R"("rival":true,"chain":{"maxStretch":1.15})", 0),
                          R"(,"platelets":[{"at":[[0,0]],"radius":5,"keepClear":0}],"absorption":{"fit":0.4})"));
  const uint32_t prey = w->amoebas()[1]->id();
  bool consume = false;
  int crossingSteps = 0, redTouches = 0;
  for (int i = 0; i < int(30 / w->timeStep()) && byId(*w, prey); ++i) {
    w->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE | (consume ? PHAGO_BUTTON_CONSUME : 0));
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "step " << i << ": " << describe(*v);
    for (const Event& e : w->events()) consume = consume || (e.type == EventType::Engulfed && e.subject == prey);
    const Amoeba* p = byId(*w, prey);
    if (!p || !p->crossing) continue;
    ++crossingSteps;
    for (b2Body* link : p->links())
      for (const b2ContactEdge* c = link->GetContactList(); c; c = c->next)
        redTouches += c->contact->IsTouching() && c->contact->IsEnabled() && kindOf(c->other) == Kind::Platelet;
  }
  ASSERT_TRUE(consume) << "the rival was never engulfed";
  EXPECT_EQ(byId(*w, prey), nullptr) << "the rival was never digested";
  ASSERT_GT(crossingSteps, 0) << "taken in clear of the player's chain: the scene no longer tests a prey across it";
  EXPECT_EQ(redTouches, 0) << "a red cell held the links of a prey still across its captor's chain";
}
