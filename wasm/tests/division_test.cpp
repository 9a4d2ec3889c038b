// Cell division and fusion (issue 16) on the real core: a split press cuts the player's cell in
// two and two of its cells that touch after the cooldown join again. Every step of every test
// keeps all invariants (invariants.h: no particle outside its cell, no self-crossing outline,
// links within their caps) and no improper entry.
#include <algorithm>
#include <cmath>

#include "invariants.h"
#include "polygon.h"
#include "test_support.h"
#include "wanderer.h"

using namespace phago;
using namespace phago::test;

namespace {

// The player's cells now.
std::vector<const Amoeba*> playerCells(const World& w) {
  std::vector<const Amoeba*> out;
  for (const auto& a : w.amoebas())
    if (a->isPlayer()) out.push_back(a.get());
  return out;
}

float chainArea(const Amoeba& a) { return polygonArea(a.outline().data(), a.outline().size()); }

// Steps once with `goal` and `buttons`, checking the invariants; false (with a failure) on a violation.
bool stepChecked(World& w, b2Vec2 goal, uint32_t buttons, int& step) {
  w.setInput(goal, buttons);
  w.step(1);
  ++step;
  if (auto v = checkInvariants(w)) {
    ADD_FAILURE() << describe(*v) << " at step " << step;
    return false;
  }
  if (w.absorption().improperEntries() != 0) {
    ADD_FAILURE() << "improper entry at step " << step;
    return false;
  }
  return true;
}

// Presses split once (one step), then holds still; steps until the player has `cells` cells or
// `seconds` pass. Returns the simulated time it took, or a negative number.
double splitUntil(World& w, b2Vec2 goal, size_t cells, double seconds) {
  int step = 0;
  const double start = w.time();
  if (!stepChecked(w, goal, PHAGO_BUTTON_SPLIT, step)) return -1;
  while (w.time() - start < seconds) {
    if (playerCells(w).size() == cells) return w.time() - start;
    if (!stepChecked(w, goal, 0, step)) return -1;
  }
  return playerCells(w).size() == cells ? w.time() - start : -1;
}

// The demo's starting cell, its fuse cooldown shortened so a test can wait it out.
std::string demoWith(const std::string& division) {
  std::string s = readScene("demo");
  const size_t brace = s.rfind('}');
  return s.substr(0, brace) + R"(,"division":)" + division + "}";
}

struct Before {
  int32_t particles;
  float chainArea, cellArea;
};

Before measureBefore(const World& w) {
  const Amoeba& p = *w.player();
  return {w.particleCount(), chainArea(p), p.area()};
}

// Areas conserved within 2 %, each daughter 40-60 % of its parent, the particle count exact.
void expectFairSplit(const World& w, const Before& before) {
  const auto cells = playerCells(w);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(w.particleCount(), before.particles);
  const float chain = chainArea(*cells[0]) + chainArea(*cells[1]);
  EXPECT_NEAR(chain / before.chainArea, 1.0f, 0.02f) << "chain areas " << chainArea(*cells[0]) << " + " << chainArea(*cells[1]);
  EXPECT_NEAR((cells[0]->area() + cells[1]->area()) / before.cellArea, 1.0f, 0.02f);
  for (const Amoeba* c : cells) {
    EXPECT_GE(c->area() / before.cellArea, 0.4f);
    EXPECT_LE(c->area() / before.cellArea, 0.6f);
    EXPECT_GE(chainArea(*c) / chain, 0.4f);
    EXPECT_LE(chainArea(*c) / chain, 0.6f);
    EXPECT_NEAR(c->areaConstraint()->target() / chainArea(*c), 1.0f, 0.05f) << "cell " << c->id();
  }
}

// Steps until the player's cells are one again or `seconds` pass, steering all at `goal`.
double fuseUntil(World& w, b2Vec2 goal, double seconds) {
  int step = 0;
  const double start = w.time();
  while (w.time() - start < seconds) {
    if (playerCells(w).size() == 1) return w.time() - start;
    if (!stepChecked(w, goal, PHAGO_BUTTON_MOVE, step)) return -1;
  }
  return playerCells(w).size() == 1 ? w.time() - start : -1;
}

} // namespace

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

TEST(Division, SisterCellsThatTouchAfterTheCooldownFuseBack) {
  auto w = makeWorld(demoWith(R"({"fuseAfter":3})"));
  const b2Vec2 aside = w->player()->centroid() + b2Vec2(30, 0);
  const Before before = measureBefore(*w);
  ASSERT_GT(splitUntil(*w, aside, 2, 2.0), 0);
  const double divided = w->time();
  // Steered at one point, the daughters crowd together and touch; none fuses before the cooldown.
  const b2Vec2 goal = w->player()->centroid() + b2Vec2(0, 25);
  const double took = fuseUntil(*w, goal, 12);
  ASSERT_GT(took, 0) << "no fusion";
  EXPECT_GE(w->time() - divided, 3.0);
  EXPECT_EQ(w->particleCount(), before.particles);
  int step = 0;
  for (int i = 0; i < 90; ++i) ASSERT_TRUE(stepChecked(*w, goal, 0, step));
  EXPECT_NEAR(chainArea(*w->player()) / before.chainArea, 1.0f, 0.02f);
  EXPECT_NEAR(w->player()->area() / before.cellArea, 1.0f, 0.02f);
}

TEST(Division, FusionJoinsWithin2sOfTouching) {
  auto w = makeWorld(demoWith(R"({"fuseAfter":0})"));
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(30, 0), 2, 2.0), 0);
  // With no cooldown the sisters, still touching at the seam, start fusing at once.
  int step = 0;
  const double start = w->time();
  while (playerCells(*w).size() == 2 && w->time() - start < 2.0)
    ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  EXPECT_EQ(playerCells(*w).size(), 1u) << "still two cells after 2 s";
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

// The chain's length over `reserve` times the circumference of a circle of its area: the same for a cell
// whose membrane is what the growth law gives its cytoplasm (the starting cell's), about sqrt 2
// for a chain that holds two cells' membranes.
float membraneRatio(const Amoeba& a) {
  const auto& o = a.outline();
  float perimeter = 0;
  for (size_t k = 0; k < o.size(); ++k) perimeter += (o[(k + 1) % o.size()] - o[k]).Length();
  return perimeter / (a.spec().chain.reserve * 2 * std::sqrt(b2_pi * chainArea(a)));
}

// The area target a cell holds for the amoebas it has engulfed (CellArea::Held::room). Not the
// target less its particles' share: a daughter's cytoplasm target is its loop's, which its
// particles need not fill alike.
float heldRoom(const Amoeba& a) { return a.areaConstraint()->held().room; }

} // namespace

TEST(Division, AFusedCellShedsTheSecondMembraneToWithin5PercentOfOneCells) {
  auto w = makeWorld(demoWith(R"({"fuseAfter":0})"));
  const Before before = measureBefore(*w);
  const float parent = membraneRatio(*w->player());
  ASSERT_GT(splitUntil(*w, w->player()->centroid() + b2Vec2(30, 0), 2, 2.0), 0);
  ASSERT_GT(fuseUntil(*w, w->player()->centroid(), 2.0), 0);
  const float fused = membraneRatio(*w->player());
  const size_t fusedLinks = w->player()->links().size();
  int step = 0;
  for (int i = 0; i < 240; ++i) ASSERT_TRUE(stepChecked(*w, w->player()->centroid(), 0, step));
  const float settled = membraneRatio(*w->player());
  std::printf("membrane / (reserve x circumference of the area): parent %.3f, fused %.3f (%zu links), 4 s later %.3f (%zu links)\n",
              parent, fused, fusedLinks, settled, w->player()->links().size());
  // Against the parent's own ratio: the cortex draws a free cell's outline in below its membrane's
  // rest length (docs/scenes.md), so a single cell's ratio is under 1.
  EXPECT_GT(fused / parent, 1.25f) << "the joined chain holds both membranes";
  EXPECT_NEAR(settled / parent, 1.0f, 0.05f);
  EXPECT_LT(w->player()->links().size(), fusedLinks * 4 / 5) << "the surplus links were shed";
  EXPECT_EQ(w->particleCount(), before.particles);
  EXPECT_EQ(w->particlesOutside(), 0u);
  EXPECT_NEAR(chainArea(*w->player()) / before.chainArea, 1.0f, 0.02f);
}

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
  const auto& o = cell.outline();
  std::vector<b2Vec2> lobe;
  for (size_t k = i;; k = (k + 1) % o.size()) {
    lobe.push_back(o[k]);
    if (k == j) break;
  }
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
