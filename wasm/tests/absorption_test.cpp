// Physical absorption and consumption (thesis 3.1.3, 3.3.1) end to end on the real core.
#include <cmath>

#include "collision.h"
#include "greedy_player.h"
#include "invariants.h"
#include "polygon.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {

std::string scene(const std::string& objects) {
  return R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4}],)" +
         objects + "}";
}

bool inside(const Amoeba& a, b2Vec2 p) { return pointInPolygon(a.outline().data(), a.outline().size(), p); }

// Distance from a point to the nearest chain circle's surface (negative: overlapping it).
float clearanceToChain(const Amoeba& a, b2Vec2 p, float r) {
  float best = 1e9f;
  for (const b2Vec2& v : a.outline()) best = std::fmin(best, (v - p).Length() - r - a.spec().chain.linkRadius);
  return best;
}

// Drives the player at `goal` until `done` or `seconds` pass; returns whether `done` happened.
template <typename Done>
bool driveUntil(World& w, b2Vec2 goal, float seconds, Done done, uint32_t buttons = PHAGO_BUTTON_MOVE) {
  const int steps = int(seconds / w.scene().physics.timeStep);
  for (int i = 0; i < steps; ++i) {
    w.setInput(goal, buttons);
    w.step(1);
    if (done()) return true;
  }
  return false;
}

// Word `word` of record `i` of `section` in the world's state buffer.
uint32_t stateWord(const World& w, layout::Section section, uint32_t i, uint32_t word) {
  const std::vector<uint32_t>& s = w.state();
  const uint32_t* e = &s[layout::kSectionTable + uint32_t(section) * layout::kTableEntryWords];
  return s[e[layout::table::kOffset] + i * e[layout::table::kStride] + word];
}

int countEvents(const World& w, EventType type) {
  int n = 0;
  for (const Event& e : w.events()) n += e.type == type;
  return n;
}

} // namespace

TEST(AgarAbsorption, CellDrivenIntoAgarTakesItInsideAndClosesTheGate) {
  auto world = makeWorld(scene(R"("agar":[{"at":[[-5,0]],"radius":0.6}])"));
  const Agar& agar = *world->agar()[0];
  const Amoeba& cell = *world->player();
  bool started = false;
  ASSERT_TRUE(driveUntil(*world, b2Vec2(30, 0), 10, [&] {
    started = started || agar.stage == Stage::Absorbing;
    return agar.stage == Stage::Absorbed;
  }));
  EXPECT_TRUE(started) << "it went through the absorbing stage";
  EXPECT_EQ(agar.owner, cell.id());
  EXPECT_TRUE(agar.gated.empty()) << "collisions with the front links are restored";
  // Wholly inside, and it stays inside while the cell keeps crawling.
  for (int i = 0; i < 300; ++i) {
    world->setInput(b2Vec2(30, 20), PHAGO_BUTTON_MOVE);
    world->step(1);
    ASSERT_TRUE(inside(cell, agar.position())) << "step " << i;
  }
  EXPECT_EQ(world->absorption().improperEntries(), 0u);
}

TEST(AgarAbsorption, NoOutcomeLeavesAnAgarHalfInside) {
  // Many agar in the way, several in flight at once, crawled through for a while.
  std::string at = "[";
  for (int i = 0; i < 12; ++i) at += (i ? "," : "") + std::string("[") + std::to_string(-8 + 3 * i) + "," + std::to_string((i % 3 - 1) * 3) + "]";
  at += "]";
  auto world = makeWorld(scene(R"("agar":[{"at":)" + at + R"(,"radius":0.55}])"));
  const Amoeba& cell = *world->player();
  int absorbed = 0, failed = 0, maxInFlight = 0;
  for (int i = 0; i < 900; ++i) {
    world->setInput(b2Vec2(60, 0), PHAGO_BUTTON_MOVE);
    world->step(1);
    int inFlight = 0;
    for (const auto& a : world->agar()) inFlight += a->stage == Stage::Absorbing;
    maxInFlight = std::max(maxInFlight, inFlight);
    for (const Event& e : world->events()) {
      if (e.kind != ObjectKind::Agar) continue;
      const Agar* a = world->population().agarById(e.subject);
      ASSERT_TRUE(a);
      const float clear = clearanceToChain(cell, a->position(), a->radius);
      if (e.type == EventType::Absorbed) {
        ++absorbed;
        EXPECT_TRUE(inside(cell, a->position()));
        EXPECT_GE(clear, -0.05f) << "absorbed agar overlaps the chain: half inside";
      } else if (e.type == EventType::AbsorptionFailed) {
        ++failed;
        EXPECT_FALSE(inside(cell, a->position()));
        EXPECT_GE(clear, -0.05f) << "released agar overlaps the chain: half inside";
      }
    }
  }
  EXPECT_GE(absorbed, 6);
  EXPECT_GE(maxInFlight, 2) << "several objects must be able to be in flight at once";
  EXPECT_EQ(world->absorption().improperEntries(), 0u);
  EXPECT_EQ(world->particlesOutside(), 0u);
}

TEST(AgarAbsorption, TouchingWithoutMovingTowardItAbsorbsNothing) {
  auto world = makeWorld(scene(R"("agar":[{"at":[[-10.2,0]],"radius":0.6}])"));
  // Crawl away from it: contact, but the wrong direction.
  driveUntil(*world, b2Vec2(-60, 0), 3, [] { return false; });
  EXPECT_EQ(world->agar()[0]->stage, Stage::Free);
}

namespace {
std::string rigidScene(float length, const std::string& extra = "") {
  return scene(R"("rigidCells":[{"at":[[-4,0]],"length":)" + std::to_string(length) +
               R"(,"speed":0}])" + extra);
}
} // namespace

TEST(RigidAbsorption, TooLargeARigidCellIsNotAbsorbed) {
  auto world = makeWorld(rigidScene(16)); // area ratio below 3
  const RigidCell& r = *world->rigidCells()[0];
  ASSERT_LT(world->player()->area(), world->scene().absorption.ratio * r.area());
  driveUntil(*world, b2Vec2(10, 0), 6, [] { return false; });
  EXPECT_EQ(r.stage, Stage::Free);
  EXPECT_EQ(world->absorption().improperEntries(), 0u) << "pushing it must not squeeze it inside";
}

TEST(RigidAbsorption, SmallEnoughRigidCellIsPulledInShrunkAndAbsorbed) {
  auto world = makeWorld(rigidScene(12));
  const RigidCell& r = *world->rigidCells()[0];
  const Amoeba& cell = *world->player();
  ASSERT_GE(cell.area(), world->scene().absorption.ratio * r.area());
  bool froze = false;
  ASSERT_TRUE(driveUntil(*world, b2Vec2(10, 0), 10, [&] {
    froze = froze || cell.frozen;
    return r.stage == Stage::Absorbed;
  }));
  EXPECT_TRUE(froze) << "the absorbing cell stops taking input while it swallows";
  EXPECT_FALSE(cell.frozen) << "and resumes afterwards";
  EXPECT_LT(r.scale(), 1.0f);
  r.forEachBody([&](b2Body* b) { EXPECT_TRUE(inside(cell, b->GetPosition())); });
  for (int i = 0; i < 240; ++i) {
    world->setInput(b2Vec2(-40, 10), PHAGO_BUTTON_MOVE);
    world->step(1);
    ASSERT_TRUE(inside(cell, r.position())) << "step " << i;
  }
  EXPECT_EQ(world->particlesOutside(), 0u);
}

TEST(RigidAbsorption, OnlyOneRigidCellInsideAtATime) {
  auto world = makeWorld(scene(R"("rigidCells":[{"at":[[-4,0],[6,0]],"length":7,"speed":0}])"));
  const RigidCell& first = *world->rigidCells()[0];
  const RigidCell& second = *world->rigidCells()[1];
  ASSERT_TRUE(driveUntil(*world, b2Vec2(30, 0), 10, [&] { return first.stage == Stage::Absorbed; }));
  EXPECT_FALSE(world->absorption().canAbsorb(world->population(), *world->player(), second));
  driveUntil(*world, b2Vec2(30, 0), 6, [] { return false; });
  EXPECT_EQ(second.stage, Stage::Free);
}

TEST(Consumption, HoldingConsumeDestroysTheObjectAndGrowsTheCell) {
  auto world = makeWorld(rigidScene(8, R"(,"agar":[{"at":[[-30,-30]],"radius":0.6}])"));
  const Amoeba& cell = *world->player();
  const RigidCell* r = world->rigidCells()[0].get();
  const uint32_t id = r->id();
  const float eaten = r->area();
  ASSERT_TRUE(driveUntil(*world, b2Vec2(10, 0), 10, [&] { return r->stage == Stage::Absorbed; }));
  // The state buffer names the owner of the swallowed cell (readers once guessed it by geometry).
  EXPECT_EQ(stateWord(*world, layout::Section::SoftBodies, 0, layout::soft_body::kOwner), cell.id());
  const int particles0 = cell.particleCount();
  const size_t links0 = cell.links().size();
  const float area0 = cell.area();
  // Holding consume (and moving) shrinks it until it is destroyed; the cell is slower meanwhile.
  bool consumed = false;
  for (int i = 0; i < 600 && !consumed; ++i) {
    world->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
    world->step(1);
    consumed = countEvents(*world, EventType::Consumed) > 0;
  }
  ASSERT_TRUE(consumed);
  EXPECT_FALSE(world->population().rigidCell(id));
  EXPECT_EQ(cell.consumedRigid, 1u);
  driveUntil(*world, b2Vec2(40, 0), 3, [] { return false; });
  const float r2 = cell.spec().cytoplasm.particleRadius * cell.spec().cytoplasm.particleRadius * b2_pi;
  // Every particle the growth promised was added and none was lost.
  EXPECT_EQ(cell.particleCount(), particles0 + int(std::lround(world->scene().absorption.growth * eaten / r2)));
  EXPECT_GT(cell.links().size(), links0);
  EXPECT_GT(cell.area(), area0);
  EXPECT_EQ(world->particlesOutside(), 0u);
  // The grown particles are generation 1 (the first meal) in the buffer; the rest are the fill.
  int grown = 0;
  for (uint32_t i = 0; i < uint32_t(cell.particleCount()); ++i) {
    const uint32_t generation = stateWord(*world, layout::Section::Particles, i, layout::particle::kGeneration);
    EXPECT_LE(generation, 1u);
    grown += generation == 1;
  }
  EXPECT_EQ(grown, cell.particleCount() - particles0);
}

// Under the area constraint the cell's drawn area follows its target, so what digestion promises
// is what the player sees: a pellet grows the cell by agarYield times its own area.
TEST(Consumption, AnAgarPelletGrowsTheCellByItsYieldTimesItsArea) {
  for (float yield : {1.0f, 8.0f}) {
    auto world = makeWorld(scene(R"("agar":[{"at":[[-5,0]],"radius":0.6}],"absorption":{"agarYield":)" +
                                 std::to_string(yield) + "}"));
    const Amoeba& cell = *world->player();
    const float pellet = world->agar()[0]->area(), before = cell.area();
    const int particles0 = cell.particleCount();
    ASSERT_TRUE(driveUntil(*world, b2Vec2(30, 0), 10, [&] { return world->agar()[0]->stage == Stage::Absorbed; }));
    ASSERT_TRUE(driveUntil(*world, cell.centroid(), 5, [&] { return world->agar().empty(); },
                           PHAGO_BUTTON_CONSUME));
    driveUntil(*world, cell.centroid(), 1, [] { return false; }, 0);
    const float r2 = cell.spec().cytoplasm.particleRadius * cell.spec().cytoplasm.particleRadius * b2_pi;
    EXPECT_EQ(cell.particleCount(), particles0 + int(std::lround(yield * pellet / r2))) << "yield " << yield;
    EXPECT_NEAR((cell.area() - before) / (yield * pellet), 1, 0.25) << "yield " << yield << ": grew "
                                                                  << cell.area() - before << " of " << before;
    EXPECT_EQ(world->particlesOutside(), 0u);
  }
}

TEST(Consumption, ConsumingSlowsTheCellMarkedly) {
  auto run = [](uint32_t buttons) {
    auto world = makeWorld(rigidScene(8));
    const RigidCell& r = *world->rigidCells()[0];
    driveUntil(*world, b2Vec2(10, 0), 10, [&] { return r.stage == Stage::Absorbed; });
    const float x0 = world->player()->centroid().x;
    driveUntil(*world, b2Vec2(x0 + 100, 0), 0.5f, [] { return false; }, buttons);
    return world->player()->centroid().x - x0;
  };
  const float normal = run(PHAGO_BUTTON_MOVE), consuming = run(PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
  EXPECT_GT(normal, 0.5f);
  EXPECT_LT(consuming, 0.6f * normal);
}

TEST(Consumption, HoldingConsumeWithNothingInsideDoesNothing) {
  auto world = makeWorld(scene(R"("agar":[{"at":[[40,40]]}])"));
  for (int i = 0; i < 600; ++i) {
    world->setInput(b2Vec2(0, 0), PHAGO_BUTTON_CONSUME);
    world->step(1);
  }
  EXPECT_EQ(world->agar().size(), 1u);
  EXPECT_EQ(world->player()->consumedAgar, 0u);
}

namespace {

// Issue 11: the greedy player chases the nearest free pellet; once one is in the gate it turns to
// the next, so the gate becomes the rear. Returns the seconds until `pellet` is absorbed (or -1).
float secondsToAbsorb(World& w, const Agar& pellet, float limit) {
  while (w.time() < limit) {
    bench::greedyInput(w, 0);
    w.step(1);
    if (pellet.stage >= Stage::Absorbed) return float(w.time());
  }
  return -1;
}

} // namespace

TEST(AgarAbsorption, PelletPressedIntoTheWallIsAbsorbedWhileTheCellTurnsToTheNext) {
  // The wall at x = -50; the cell comes up along it to a pellet on it, the next one further up.
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":100,"height":70},
    "amoebas":[{"x":-40,"y":-12,"radius":9,"player":true,"speed":4}],
    "agar":[{"at":[[-49.35,2],[-49.35,14]],"radius":0.6}]})");
  const Agar& first = *world->agar()[0];
  const Agar& next = *world->agar()[1];
  EXPECT_GT(secondsToAbsorb(*world, first, 12), 0) << "the pellet on the wall was never absorbed";
  EXPECT_GT(secondsToAbsorb(*world, next, 30), 0) << "the next pellet along the wall was never absorbed";
  EXPECT_EQ(world->absorption().improperEntries(), 0u);
  EXPECT_EQ(world->particlesOutside(), 0u);
}

TEST(AgarAbsorption, PelletPressedIntoAPlateletIsAbsorbedWhileTheCellTurnsToTheNext) {
  auto world = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":80},
    "amoebas":[{"x":-26,"y":0,"radius":9,"player":true,"speed":4}],
    "platelets":[{"at":[[0,0]],"radius":5}],
    "agar":[{"at":[[-5.75,0],[-20,-18]],"radius":0.6}]})");
  const Agar& first = *world->agar()[0];
  const Agar& next = *world->agar()[1];
  EXPECT_GT(secondsToAbsorb(*world, first, 12), 0) << "the pellet on the platelet was never absorbed";
  EXPECT_GT(secondsToAbsorb(*world, next, 30), 0);
  EXPECT_EQ(world->absorption().improperEntries(), 0u);
  EXPECT_EQ(world->particlesOutside(), 0u);
}

// A paramecium being digested shrinks to a fifth of its size in about a second. Made lighter every
// step, its bodies were struck by the impulses Box2D warm-starts from the step before and shaken by
// their own contacts (before the fix at up to 80 units/s in this test, 120 in the survival soak at
// low, where the kernel left its ring). Held inside a crawling cell it rides with its digester: no
// body of it moves at more than twice the cell's crawl (4 units/s; the shrink places its bodies, it
// gives them no velocity), and its kernel stays inside its ring every step, at every level.
TEST(Consumption, AParameciumBeingDigestedRidesWithItsDigesterAndKeepsItsKernelInItsRing) {
  const std::string json = R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":100},
    "physics":{"linearDamping":2.5},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"speed":4,
      "chain":{"linkRadius":0.78,"linkSpacing":1.2,"maxStretch":1.15,"density":1.0},
      "cytoplasm":{"particleRadius":0.35,"fill":0.78,"damping":0.5,"viscosity":0.25}}],
    "rigidCells":[{"at":[[-3,0]],"length":8,"speed":0}]})";
  for (const QualitySpec& q : levels()) {
    for (uint32_t seed : {1u, 2u, 3u, 4u}) {
      auto world = makeWorld(json, seed);
      std::string error;
      ASSERT_TRUE(world->setQuality(q, error)) << error;
      const RigidCell* r = world->rigidCells()[0].get();
      ASSERT_TRUE(driveUntil(*world, b2Vec2(10, 0), 10, [&] { return r->stage == Stage::Absorbed; }));
      const float bound = 2 * world->player()->spec().speed;
      const b2Vec2 heading(std::cos(1.3f * float(seed)), std::sin(1.3f * float(seed)));
      float fastest = 0, at = 1;
      for (int i = 0; i < 600 && !world->rigidCells().empty(); ++i) {
        world->setInput(world->player()->centroid() + 30 * heading, PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
        world->step(1);
        if (auto v = checkInvariants(*world))
          FAIL() << q.name << " seed " << seed << " step " << i << ": " << describe(*v);
        if (world->rigidCells().empty()) break;
        r->forEachBody([&](b2Body* b) {
          if (b->GetLinearVelocity().Length() > fastest) fastest = b->GetLinearVelocity().Length(), at = r->scale();
        });
      }
      EXPECT_TRUE(world->rigidCells().empty()) << q.name << " seed " << seed << ": never digested";
      EXPECT_LT(fastest, bound) << q.name << " seed " << seed << ": a body at " << fastest << " units/s at scale " << at;
    }
  }
}

TEST(RigidAbsorption, AParameciumWhosePullTimesOutWithItsKernelInsideIsTakenInNotLetGoAcrossTheChain) {
  // Survival soak, ultra: a small daughter of the player swallowed a paramecium it had no room
  // for; pressed ahead of it, the cell slid on and the pull timed out with the kernel inside and
  // part of the rings outside. Let go there (free, shrunk), the cell's links lay between its
  // kernel and its rings; the paramecium stayed tangled in the chain (improper entries) and
  // minutes later its kernel was out of its ring. Here a kinematic disc pushes the cell aside
  // while it swallows a paramecium too big to lie clear inside it: timed out with its kernel
  // inside, it is taken in, passes the chain until clear, and its kernel stays in its ring.
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":120},
    "amoebas":[{"x":-10,"y":0,"radius":6,"player":true,"speed":4}],
    "rigidCells":[{"at":[[5,0]],"length":10,"speed":0}],
    "absorption":{"ratio":2,"fit":0.5}})");
  std::string error;
  ASSERT_TRUE(w->setQuality(levels()[3], error)) << error; // ultra
  const RigidCell& r = *w->rigidCells()[0];
  b2BodyDef def;
  def.type = b2_kinematicBody;
  def.position.Set(-10, -9.5);
  b2Body* disc = w->box2d().CreateBody(&def);
  tag(disc, Kind::Wall, 0);
  b2CircleShape shape;
  shape.m_radius = 2.5;
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.filter.categoryBits = kWall;
  disc->CreateFixture(&fixture);
  int started = 0, failed = 0, taken = 0;
  bool timedOutAcross = false; // at its outcome, part of it outside the cell or on its chain
  for (int i = 0; i < int(14 / w->timeStep()); ++i) {
    disc->SetLinearVelocity(b2Vec2(0, started && !failed && !taken ? 4.0f : 0.0f));
    w->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE);
    w->step(1);
    for (const Event& e : w->events()) {
      const bool outcome = e.type == EventType::Absorbed || e.type == EventType::AbsorptionFailed;
      if (outcome && !failed && !taken)
        r.forEachBody([&](b2Body* b) {
          timedOutAcross = timedOutAcross || !inside(*w->player(), b->GetPosition()) ||
                           clearanceToChain(*w->player(), b->GetPosition(), r.satelliteRadius()) < 0;
        });
      started += e.type == EventType::AbsorptionStarted;
      failed += e.type == EventType::AbsorptionFailed;
      taken += e.type == EventType::Absorbed;
    }
    if (auto v = checkInvariants(*w)) FAIL() << "step " << i << ": " << describe(*v);
  }
  ASSERT_EQ(started, 1);
  EXPECT_TRUE(timedOutAcross) << "the push no longer leaves it across the chain: the scene no longer tests the timeout";
  EXPECT_EQ(failed, 0) << "let go with its kernel inside the cell";
  EXPECT_EQ(taken, 1);
  EXPECT_EQ(w->absorption().improperEntries(), 0u);
  // Too long to lie clear in so small a cell, it is digested across the chain, the kernel in its ring.
  for (int i = 0; i < int(30 / w->timeStep()) && !w->rigidCells().empty(); ++i) {
    w->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME);
    w->step(1);
    if (auto v = checkInvariants(*w)) FAIL() << "digesting, step " << i << ": " << describe(*v);
  }
  EXPECT_TRUE(w->rigidCells().empty()) << "not digested";
}
