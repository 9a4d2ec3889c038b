// Cell division (issue 16) on the real core: a split press cuts the player's cell in two, its
// furrow keeping each lobe's share of the area and growing each daughter's membrane; fusion is in
// fusion_test.cpp. Every step of every test keeps all invariants (invariants.h: no particle
// outside its cell, no self-crossing outline, links within their caps) and no improper entry.
#include <algorithm>
#include <cmath>

#include "body_tag.h"
#include "collision.h"
#include "division_support.h"
#include "wanderer.h"

using namespace phago;
using namespace phago::test;

TEST(Division, SimulationCellSplitsWithin2sConservingAreaAndParticles) {
  auto w = makeWorld(readScene("demo"));
  const b2Vec2 goal = w->player()->centroid() + b2Vec2(30, 0);
  ASSERT_TRUE(w->division().canDivide(w->population(), *w->player())) << "area " << w->player()->area();
  const Before before = measureBefore(*w);
  const double took = splitUntil(*w, goal, 2, 2.0);
  ASSERT_GT(took, 0) << "no division within 2 s";
  int step = 0;
  for (int i = 0; i < 60; ++i) ASSERT_TRUE(stepChecked(*w, goal, 0, step)); // a second to round up
  expectFairSplit(*w, before);
  // The daughters part along the goal direction: the furrow runs across it.
  const auto cells = playerCells(*w);
  const b2Vec2 apart = cells[1]->centroid() - cells[0]->centroid();
  EXPECT_GT(std::fabs(apart.x), 2 * std::fabs(apart.y)) << apart.x << ", " << apart.y;
}

TEST(Division, BothDaughtersCrawlTowardTheGoal) {
  auto w = makeWorld(readScene("demo"));
  const b2Vec2 goal = w->player()->centroid() + b2Vec2(0, 40);
  ASSERT_GT(splitUntil(*w, goal, 2, 2.0), 0);
  const auto cells = playerCells(*w);
  std::vector<float> start;
  for (const Amoeba* c : cells) start.push_back((goal - c->centroid()).Length());
  int step = 0;
  for (int i = 0; i < 180; ++i) ASSERT_TRUE(stepChecked(*w, goal, PHAGO_BUTTON_MOVE, step));
  for (size_t k = 0; k < cells.size(); ++k)
    EXPECT_LT((goal - cells[k]->centroid()).Length(), start[k] - 3) << "cell " << cells[k]->id();
}

TEST(Division, GameCellMustGrowBeforeItCanDivide) {
  auto w = makeWorld(readScene("game"));
  Amoeba& cell = *const_cast<Amoeba*>(w->player());
  EXPECT_FALSE(w->division().canDivide(w->population(), cell)) << "area " << cell.area();
  ASSERT_LT(splitUntil(*w, cell.centroid() + b2Vec2(20, 0), 2, 1.0), 0) << "divided without growing";
  // What about half a minute of eating brings (thesis growth: particle area per area eaten).
  cell.grow(2 * w->scene().division.minArea - cell.area() + 1);
  int step = 0;
  while (cell.growing()) ASSERT_TRUE(stepChecked(*w, cell.centroid(), 0, step));
  EXPECT_TRUE(w->division().canDivide(w->population(), cell)) << "area " << cell.area();
  EXPECT_GT(splitUntil(*w, cell.centroid() + b2Vec2(20, 0), 2, 2.0), 0);
}

TEST(Division, SplitAndFuseAtEveryQualityLevel) {
  for (const QualitySpec& q : levels()) {
    SCOPED_TRACE("quality " + q.name);
    auto w = makeWorld(demoWith(R"({"fuseAfter":2})"));
    std::string error;
    ASSERT_TRUE(w->setQuality(q, error)) << error;
    const Before before = measureBefore(*w);
    ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(30, 0), 2, 2.0), 0);
    int step = 0;
    for (int i = 0; i < 60 * q.substeps; ++i) ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
    expectFairSplit(*w, before);
    ASSERT_GT(fuseUntil(*w, w->player()->centroid() + b2Vec2(0, 25), 12), 0);
    EXPECT_EQ(w->particleCount(), before.particles);
  }
}

TEST(Division, LevelChangeInTheMiddleOfADivision) {
  const auto all = levels();
  for (size_t from = 0; from < all.size(); ++from) {
    const QualitySpec& to = all[(from + 2) % all.size()];
    SCOPED_TRACE("quality " + all[from].name + " -> " + to.name);
    auto w = makeWorld(readScene("demo"));
    std::string error;
    ASSERT_TRUE(w->setQuality(all[from], error)) << error;
    const b2Vec2 goal = w->player()->centroid() + b2Vec2(30, 0);
    int step = 0;
    ASSERT_TRUE(stepChecked(*w, goal, PHAGO_BUTTON_SPLIT, step));
    const double start = w->time();
    while (w->time() - start < 0.5) ASSERT_TRUE(stepChecked(*w, goal, 0, step));
    ASSERT_EQ(playerCells(*w).size(), 1u);
    ASSERT_TRUE(w->setQuality(to, error)) << error;
    const Before before = measureBefore(*w);
    while (playerCells(*w).size() == 1 && w->time() - start < 2.0) ASSERT_TRUE(stepChecked(*w, goal, 0, step));
    ASSERT_EQ(playerCells(*w).size(), 2u) << "no division within 2 s of the press";
    for (int i = 0; i < 60 * to.substeps; ++i) ASSERT_TRUE(stepChecked(*w, goal, 0, step));
    expectFairSplit(*w, before);
  }
}

TEST(Division, AbsorbedAgarStaysWithTheDaughterHoldingIt) {
  // Agar placed inside the cell on both sides of the coming furrow: absorbed by driving over it.
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4}],
    "agar":[{"at":[[-9,3],[-9,-3]],"radius":0.6}]})");
  int step = 0;
  const b2Vec2 right(30, 0);
  while (w->time() < 15) {
    int absorbed = 0;
    for (const auto& g : w->agar()) absorbed += g->stage == Stage::Absorbed;
    if (absorbed == 2) break;
    ASSERT_TRUE(stepChecked(*w, right, PHAGO_BUTTON_MOVE, step));
  }
  for (const auto& g : w->agar()) ASSERT_EQ(g->stage, Stage::Absorbed);
  // Split along the line of the two pellets' centre, across the way up: one pellet each side.
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(0, 30), 2, 2.0), 0);
  for (int i = 0; i < 30; ++i) ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  for (const auto& g : w->agar()) {
    const Amoeba* owner = w->population().amoeba(g->owner);
    ASSERT_NE(owner, nullptr);
    EXPECT_TRUE(pointInPolygon(owner->outline().data(), owner->outline().size(), g->position())) << "agar " << g->id();
  }
}

TEST(Division, SplitPressedWhileSwallowingARigidCellDoesNothing) {
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4}],
    "rigidCells":[{"at":[[-5,0]],"length":8,"speed":0}]})");
  int step = 0;
  while (!w->player()->frozen && w->time() < 10) ASSERT_TRUE(stepChecked(*w, b2Vec2(30, 0), PHAGO_BUTTON_MOVE, step));
  ASSERT_TRUE(w->player()->frozen) << "never swallowed the paramecium";
  EXPECT_FALSE(w->division().canDivide(w->population(), *w->player()));
  ASSERT_TRUE(stepChecked(*w, b2Vec2(30, 0), PHAGO_BUTTON_MOVE | PHAGO_BUTTON_SPLIT, step));
  EXPECT_EQ(w->division().stage(w->player()->id()), Remodel::None);
}

TEST(Division, ACellHoldingASwallowedParameciumDividesOnlyOnceItIsDigested) {
  // A paramecium swallowed at full size lies about the centroid, where the furrow would close:
  // pressed flat between the closing links its kernel left its ring (30-minute survival soak, high).
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4}],
    "rigidCells":[{"at":[[-5,0]],"length":9,"speed":0}]})");
  int step = 0;
  const RigidCell& r = *w->rigidCells()[0];
  while (r.stage != Stage::Absorbed && w->time() < 10) ASSERT_TRUE(stepChecked(*w, b2Vec2(30, 0), PHAGO_BUTTON_MOVE, step));
  ASSERT_EQ(r.stage, Stage::Absorbed) << "never swallowed the paramecium";
  ASSERT_FLOAT_EQ(r.scale(), 1.0f);
  // Split pressed across it and held still for the furrow's time and its grace: nothing divides.
  ASSERT_TRUE(stepChecked(*w, w->player()->centroid() + b2Vec2(0, 30), PHAGO_BUTTON_SPLIT, step));
  EXPECT_EQ(w->division().stage(w->player()->id()), Remodel::None);
  const double pressed = w->time();
  while (w->time() < pressed + 3) ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  EXPECT_EQ(playerCells(*w).size(), 1u);
  // Digested, it no longer holds the cell back.
  while (!w->rigidCells().empty() && w->time() < pressed + 20)
    ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), PHAGO_BUTTON_CONSUME, step));
  ASSERT_TRUE(w->rigidCells().empty()) << "never digested the paramecium";
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(0, 30), 2, 3.0), 0);
}

TEST(Division, AFurrowThatLetsGoGivesBackItsExtraMembrane) {
  // Survival soak, high: a furrow that could not close across a swallowed paramecium let go after
  // its two furrow times and grace, and the cell kept the membrane it had grown for two daughters
  // (85 links where its area's growth law gives 59); slack, it later let particles out. A
  // kinematic bar through the centre of the demo cell, along the goal, holds its furrow open the same way.
  for (const QualitySpec& q : levels()) {
    SCOPED_TRACE("quality " + q.name);
    auto w = makeWorld(readScene("demo"));
    std::string error;
    ASSERT_TRUE(w->setQuality(q, error)) << error;
    const Amoeba& cell = *w->player();
    const int law = cell.linkTargetForShare(1);
    b2BodyDef def;
    def.type = b2_kinematicBody;
    def.position = cell.centroid();
    b2Body* bar = w->box2d().CreateBody(&def);
    tag(bar, Kind::Wall, 0);
    b2PolygonShape shape;
    shape.SetAsBox(3, 0.3f); // along the goal: the closing links cannot meet across it nor slip past it
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.filter.categoryBits = kWall;
    bar->CreateFixture(&fixture);
    int step = 0;
    for (int i = 0; i < 60 * q.substeps; ++i) ASSERT_TRUE(stepChecked(*w, cell.centroid(), 0, step)); // the cytoplasm flows round it
    ASSERT_TRUE(stepChecked(*w, cell.centroid() + b2Vec2(30, 0), PHAGO_BUTTON_SPLIT, step));
    ASSERT_EQ(w->division().stage(cell.id()), Remodel::Dividing);
    const double pressed = w->time();
    size_t grown = 0;
    while (w->division().stage(cell.id()) == Remodel::Dividing && w->time() < pressed + 4) {
      grown = std::max(grown, cell.links().size());
      ASSERT_TRUE(stepChecked(*w, cell.centroid(), 0, step));
    }
    ASSERT_EQ(w->division().stage(cell.id()), Remodel::None);
    ASSERT_EQ(playerCells(*w).size(), 1u) << "the bar should have held the furrow open";
    ASSERT_GT(double(grown), 1.25 * law) << "the furrow grew the two daughters' membrane";
    // Let go, the cell draws the extra membrane in, as a fused cell does, and sheds the surplus links.
    const double letGo = w->time();
    while (w->time() < letGo + 3) ASSERT_TRUE(stepChecked(*w, cell.centroid(), 0, step));
    std::printf("%s: %d links at the growth law, %zu grown by the furrow, %zu 3 s after it let go\n", q.name.c_str(), law, grown, cell.links().size());
    EXPECT_LE(double(cell.links().size()), 1.05 * law);
    const float membrane = float(cell.links().size()) * cell.restLength();
    const float circle = cell.spec().chain.reserve * 2 * std::sqrt(b2_pi * chainArea(cell));
    EXPECT_LE(membrane / circle, 1.1f) << "membrane " << membrane << " for " << circle << " at the growth law";
    // And it can divide again, once the bar is out of the way.
    w->box2d().DestroyBody(bar);
    for (int i = 0; i < 60 * q.substeps; ++i) ASSERT_TRUE(stepChecked(*w, cell.centroid(), 0, step));
    EXPECT_GT(splitUntil(*w, cell.centroid() + b2Vec2(30, 0), 2, 3.0), 0);
  }
}

TEST(Division, SplitPressedWhileAnAgarPassesTheGateDividesOnceItIsThrough) {
  // With short gates a cell eating its way along nearly always has a pellet in its gate (the
  // merged pace: every press in a 20 s run was refused); one press must still divide it.
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4}],
    "agar":[{"at":[[-9,0]],"radius":0.6}]})");
  int step = 0;
  const b2Vec2 right(30, 0);
  const auto& agar = *w->agar().front();
  while (agar.stage != Stage::Absorbing && w->time() < 10) ASSERT_TRUE(stepChecked(*w, right, PHAGO_BUTTON_MOVE, step));
  ASSERT_EQ(agar.stage, Stage::Absorbing) << "the agar never entered the gate";
  ASSERT_FALSE(w->division().canDivide(w->population(), *w->player()));
  ASSERT_TRUE(w->division().roomToDivide(w->population(), *w->player()));
  ASSERT_TRUE(stepChecked(*w, right, PHAGO_BUTTON_MOVE | PHAGO_BUTTON_SPLIT, step));
  EXPECT_EQ(w->division().stage(w->player()->id()), Remodel::None) << "divided with the agar in the gate";
  const double pressed = w->time();
  while (playerCells(*w).size() == 1 && w->time() - pressed < 4) ASSERT_TRUE(stepChecked(*w, right, PHAGO_BUTTON_MOVE, step));
  EXPECT_EQ(playerCells(*w).size(), 2u) << "the press was lost";
  EXPECT_NE(agar.stage, Stage::Absorbing);
}

TEST(Division, SisterCellsNeverEngulfEachOther) {
  // Sisters fuse (after the cooldown); one three times the other's area must not engulf it.
  auto w = makeWorld(demoWith(R"({"fuseAfter":100})"));
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(0, 30), 2, 2.0), 0);
  const auto cells = playerCells(*w);
  Amoeba& big = *const_cast<Amoeba*>(cells[0]);
  const Amoeba& small = *cells[1];
  big.grow(3.5f * small.area() - big.area());
  int step = 0;
  while (big.growing()) ASSERT_TRUE(stepChecked(*w, big.centroid(), 0, step));
  ASSERT_TRUE(w->absorption().bigEnough(big, small)) << big.area() << " vs " << small.area();
  EXPECT_FALSE(w->absorption().canEngulf(w->population(), big, small));
  // Driven into its sister for two seconds, nothing starts.
  uint32_t engulfing = 0;
  const double start = w->time();
  while (w->time() - start < 2) {
    ASSERT_TRUE(stepChecked(*w, small.centroid(), PHAGO_BUTTON_MOVE, step));
    for (const Event& e : w->events()) engulfing += e.type == EventType::EngulfingStarted;
  }
  EXPECT_EQ(engulfing, 0u);
  EXPECT_EQ(playerCells(*w).size(), 2u);
}

TEST(Division, HeldSplitDividesOnceUntilReleased) {
  auto w = makeWorld(readScene("demo"));
  int step = 0;
  const b2Vec2 goal = w->player()->centroid() + b2Vec2(30, 0);
  while (w->time() < 4) ASSERT_TRUE(stepChecked(*w, goal, PHAGO_BUTTON_SPLIT, step));
  EXPECT_EQ(playerCells(*w).size(), 2u);
}

TEST(Division, ReplayWithDivisionsReachesTheSameHash) {
  auto run = [] {
    auto w = makeWorld(demoWith(R"({"fuseAfter":2})"), 7);
    for (int i = 0; i < 600; ++i) {
      const b2Vec2 goal = w->player()->centroid() + b2Vec2(float(20 * std::cos(i * 0.01)), float(20 * std::sin(i * 0.01)));
      const uint32_t split = (i % 200 == 10) ? PHAGO_BUTTON_SPLIT : 0;
      w->setInput(goal, PHAGO_BUTTON_MOVE | split);
      w->step(1);
    }
    return w->state()[layout::header::kHash];
  };
  EXPECT_EQ(run(), run());
}

namespace {

// The area target a cell holds for the amoebas it has engulfed (CellArea::Held::room). Not the
// target less its particles' share: a daughter's cytoplasm target is its loop's, which its
// particles need not fill alike.
float heldRoom(const Amoeba& a) { return a.areaConstraint()->held().room; }

} // namespace

TEST(Division, AnEngulfedRivalGoesWithItsRoomToTheDaughterHoldingIt) {
  // The player engulfs a small rival that cannot move (speed 0), then divides while holding it.
  const std::string text =
      R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":90},"amoebas":[)"
      R"({"x":-25,"y":0,"radius":13,"player":true},{"x":2,"y":0,"radius":5,"speed":0,"rival":true}]})";
  auto w = makeWorld(text);
  const Amoeba& rival = *w->amoebas()[1];
  int step = 0;
  for (int i = 0; i < 1200 && rival.stage != Stage::Absorbed; ++i) ASSERT_TRUE(stepChecked(*w, b2Vec2(6, 0), PHAGO_BUTTON_MOVE, step));
  ASSERT_EQ(rival.stage, Stage::Absorbed);
  const float held = rival.heldByOwner;
  ASSERT_GT(held, 0);
  EXPECT_NEAR(heldRoom(*w->player()), held, 0.02f * held);
  const int32_t particles = w->particleCount();
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(0, 30), 2, 3.0), 0);
  EXPECT_EQ(w->particleCount(), particles);
  for (int i = 0; i < 120; ++i) ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  const Amoeba* holder = nullptr;
  for (const Amoeba* c : playerCells(*w))
    if (pointInPolygon(c->outline().data(), c->outline().size(), rival.centroid())) holder = c;
  ASSERT_NE(holder, nullptr) << "the rival is in neither daughter";
  EXPECT_EQ(rival.owner, holder->id());
  EXPECT_EQ(rival.stage, Stage::Absorbed);
  for (const Amoeba* c : playerCells(*w)) EXPECT_NEAR(heldRoom(*c), c == holder ? held : 0.0f, 0.05f * held) << "cell " << c->id();
}

namespace {

// The inner rung (i, j) of the furrow's closing pulls in `cell` (the stiff distance joints
// Division draws, division.h; the outer rung is i - 1, j + 1), as link indices; false with none.
bool furrowEnds(World& w, const Amoeba& cell, size_t& i, size_t& j) {
  const auto& links = cell.links();
  const size_t n = links.size();
  std::vector<std::pair<size_t, size_t>> rungs;
  for (b2Joint* joint = w.box2d().GetJointList(); joint; joint = joint->GetNext()) {
    if (joint->GetType() != e_distanceJoint ||
        static_cast<b2DistanceJoint*>(joint)->GetFrequency() != w.scene().division.pullHz)
      continue;
    const size_t a = size_t(std::find(links.begin(), links.end(), joint->GetBodyA()) - links.begin());
    const size_t b = size_t(std::find(links.begin(), links.end(), joint->GetBodyB()) - links.begin());
    if (a < n && b < n) rungs.push_back({a, b});
  }
  if (rungs.size() != 2) return false;
  const bool first = rungs[1].first == (rungs[0].first + n - 1) % n;
  i = rungs[first ? 0 : 1].first;
  j = rungs[first ? 0 : 1].second;
  return true;
}

// The chain area of the loop i..j of `cell`'s outline, closed by the chord j-i.
float lobeArea(const Amoeba& cell, size_t i, size_t j) {
  const std::vector<b2Vec2> lobe = chordLoops(cell.outline(), i, j)[0];
  return polygonArea(lobe.data(), lobe.size());
}

} // namespace

TEST(Division, EachLobeKeepsItsShareOfTheAreaWhileTheFurrowCloses) {
  // Two lobes joined at a waist press their cytoplasm into each other; the smaller, more tightly
  // curved one presses harder and empties into the larger unless each holds its own area (the
  // demo soak's split that began 62:38 was cut 78:22, its larger daughter's chain too short to
  // hold it). A crawling cell is egg-shaped: a furrow across its heading cuts it unevenly.
  auto w = makeWorld(readScene("demo"));
  const b2Vec2 goal = w->player()->centroid() + b2Vec2(60, 25);
  int step = 0;
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(stepChecked(*w, goal, PHAGO_BUTTON_MOVE, step));
  ASSERT_TRUE(stepChecked(*w, goal, PHAGO_BUTTON_MOVE | PHAGO_BUTTON_SPLIT, step));
  size_t i = 0, j = 0;
  ASSERT_TRUE(furrowEnds(*w, *w->player(), i, j)) << "no furrow";
  const float start = lobeArea(*w->player(), i, j) / chainArea(*w->player());
  ASSERT_LT(start, 0.42f) << "the furrow should cut this cell unevenly";
  ASSERT_GT(splitUntil(*w, goal, 2, 2.0), 0);
  const auto cells = playerCells(*w);
  const float cut = chainArea(*cells[0]) / (chainArea(*cells[0]) + chainArea(*cells[1]));
  std::printf("lobe i..j: %.3f of the chain's area at the furrow's start, %.3f at the cut\n", start, cut);
  EXPECT_NEAR(cut, start, 0.03f);
  // Each daughter's area target is its loop's area: nothing jumps at the cut.
  for (const Amoeba* c : cells) EXPECT_NEAR(c->areaConstraint()->target() / chainArea(*c), 1.0f, 0.02f) << "cell " << c->id();
}

TEST(Division, EachDaughterGrowsItsMembraneAmongPlatelets) {
  // A new link is born outward of its gap, so not where a platelet presses on the cell: the
  // furrow puts each one in the widest clear gap of its side until the side has its links. Gaps
  // planned in advance were lost when taken (8-13 of about 22 in the demo soak), and the lobe left
  // short of membrane was stretched past its caps as the furrow closed. The demo's cell crawls on
  // the soak's seeded AI among the platelets, then splits.
  auto w = makeWorld(readScene("demo"));
  Wanderer ai(1, w->dish().min, w->dish().max);
  int step = 0;
  for (int k = 0; k < 899; ++k) ASSERT_TRUE(stepChecked(*w, ai.goal(w->player()->centroid(), w->timeStep()), PHAGO_BUTTON_MOVE, step));
  const b2Vec2 goal = ai.goal(w->player()->centroid(), w->timeStep());
  ASSERT_GT(splitUntil(*w, goal, 2, 2.0), 0) << "no division within 2 s";
  // The membrane a cell of its area has at the growth law (reserve x a circle's perimeter).
  for (const Amoeba* c : playerCells(*w)) {
    const float membrane = float(c->links().size()) * c->restLength();
    const float law = c->spec().chain.reserve * 2 * std::sqrt(b2_pi * chainArea(*c));
    std::printf("cell %u: %zu links, membrane %.1f for %.1f at the growth law\n", c->id(), c->links().size(), membrane, law);
    EXPECT_GE(membrane / law, 0.9f) << "cell " << c->id();
  }
}
