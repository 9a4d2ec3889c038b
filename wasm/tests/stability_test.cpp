// Numerical stability at the extremes: every step of every test keeps all invariants
// (invariants.h); a failure names the invariant, the object and the step.
#include <cmath>

#include "invariants.h"
#include "rng.h"
#include "test_support.h"
#include "wanderer.h"

using namespace phago;
using namespace phago::test;

namespace {

// Steps `seconds` of simulated time, asking `input` for the player's goal and buttons before
// each step, and checks the invariants after each.
template <typename Input>
void runChecked(World& w, double seconds, Input input) {
  const int steps = int(seconds / w.timeStep());
  for (int i = 0; i < steps; ++i) {
    b2Vec2 goal(0, 0);
    uint32_t buttons = 0;
    input(i, goal, buttons);
    w.setInput(goal, buttons);
    w.step(1);
    if (auto v = checkInvariants(w)) FAIL() << describe(*v) << " at step " << i;
  }
}

std::string withPhysics(const std::string& physics) {
  return R"({"format":"phago-scene","version":1,"dish":{"width":130,"height":100},"physics":)" + physics + R"(,
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true}],
    "platelets":[{"count":25,"keepClear":14}],"agar":[{"count":20}],"rigidCells":[{"count":3,"length":[8,12]}]})";
}

b2Vec2 toward(const World& w, float dx, float dy) { return w.player()->centroid() + b2Vec2(dx, dy); }

} // namespace

TEST(Stability, CoarseAndFineTimeSteps) {
  for (const char* dt : {"0.033333", "0.0041667"}) {
    auto w = makeWorld(withPhysics(std::string(R"({"timeStep":)") + dt + "}"));
    runChecked(*w, 20, [&](int i, b2Vec2& g, uint32_t& b) {
      g = b2Vec2(30 * std::cos(i * 0.01f), 25 * std::sin(i * 0.013f));
      b = PHAGO_BUTTON_MOVE;
    });
  }
}

TEST(Stability, GoalFlippingSidesEveryStepForAMinute) {
  auto w = makeWorld(withPhysics("{}"));
  runChecked(*w, 60, [&](int i, b2Vec2& g, uint32_t& b) {
    g = toward(*w, i % 2 ? 30.0f : -30.0f, 0);
    b = PHAGO_BUTTON_MOVE;
  });
}

TEST(Stability, GoalAMillionUnitsAway) {
  auto w = makeWorld(withPhysics("{}"));
  runChecked(*w, 30, [&](int, b2Vec2& g, uint32_t& b) {
    g = b2Vec2(1e6f, 3e5f);
    b = PHAGO_BUTTON_MOVE;
  });
}

TEST(Stability, ConsumeHeldForAMinuteWithNothingInside) {
  auto w = makeWorld(withPhysics("{}"));
  runChecked(*w, 60, [&](int, b2Vec2& g, uint32_t& b) {
    g = w->player()->centroid();
    b = PHAGO_BUTTON_CONSUME;
  });
}

TEST(Stability, CellGrownToTenTimesItsArea) {
  // A line of agar worth far more than the cell, consumed on the way with a generous growth.
  std::string at = "[";
  for (int i = 0; i < 40; ++i) at += (i ? "," : "") + std::string("[") + std::to_string(-60 + 3 * i) + "," + std::to_string((i % 5) - 2) + "]";
  at += "]";
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":200,"height":140},
    "amoebas":[{"x":-80,"y":0,"radius":8,"player":true}],
    "agar":[{"at":)" + at + R"(,"radius":0.75}],"absorption":{"growth":30}})");
  const float area0 = w->player()->area();
  runChecked(*w, 70, [&](int i, b2Vec2& g, uint32_t& b) {
    // Along the line, then round the dish while the growth settles.
    g = w->player()->centroid().x < 60 && i < 3000 ? b2Vec2(90, 0) : b2Vec2(60 * std::cos(i * 0.004f), 40 * std::sin(i * 0.004f));
    b = PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME;
  });
  EXPECT_GE(w->player()->area(), 10 * area0);
}

TEST(Stability, SmallestAndLargestCells) {
  for (const char* amoeba : {R"({"x":0,"y":0,"radius":3,"player":true,"cytoplasm":{"particleRadius":0.3}})",
                             R"({"x":0,"y":0,"radius":30,"player":true})"}) {
    auto w = makeWorld(std::string(R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":160},"amoebas":[)") +
                       amoeba + R"(],"platelets":[{"count":12,"keepClear":34}]})");
    if (w->player()->spec().radius > 20) {
      EXPECT_GT(w->player()->particleCount(), 4000);
    }
    runChecked(*w, 15, [&](int i, b2Vec2& g, uint32_t& b) {
      g = b2Vec2(50 * std::cos(i * 0.01f), 50 * std::sin(i * 0.01f));
      b = PHAGO_BUTTON_MOVE;
    });
  }
}

TEST(Stability, CrushedAgainstAWallByPlatelets) {
  // Two dozen platelets anchored a little inside the cell's place in a corner: their anchor
  // springs press them into it from every side while it drives into the walls.
  // They overlap one another, so the scene is built as a pile (makePile).
  std::vector<std::pair<float, float>> at;
  const float cx = -26, cy = -16, reach = 9 + 3.5f - 1.2f;
  for (int k = 0; k < 40 && at.size() < 24; ++k) {
    const float a = 2 * b2_pi * float(k) / 40, x = cx + reach * std::cos(a), y = cy + reach * std::sin(a);
    if (x < -36.5f || y < -26.5f) continue; // inside the dish
    at.emplace_back(x, y);
  }
  auto w = makePile(R"({"format":"phago-scene","version":1,"dish":{"width":80,"height":60},
    "amoebas":[{"x":-26,"y":-16,"radius":9,"player":true}],
    "platelets":[{"radius":[3.4,3.6],"satellites":14,"satelliteRadius":0.45,"kernelRadius":1,
      "anchor":{"pull":20}}]})", [&](SceneSpec& s) { s.platelets[0].at = at; });
  runChecked(*w, 30, [&](int, b2Vec2& g, uint32_t& b) {
    g = b2Vec2(-100, -100);
    b = PHAGO_BUTTON_MOVE;
  });
}

TEST(Stability, RigidCellsPiledOnTheCell) {
  auto w = makeWorld(R"({"format":"phago-scene","version":1,"dish":{"width":70,"height":50},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true}],
    "rigidCells":[{"at":[[-8,0],[-20,12],[-20,-12],[-28.5,0],[-8,14],[-8,-14]],"length":12,"speed":6}]})");
  runChecked(*w, 30, [&](int i, b2Vec2& g, uint32_t& b) {
    g = toward(*w, 20 * std::cos(i * 0.02f), 20 * std::sin(i * 0.02f));
    b = PHAGO_BUTTON_MOVE;
  });
}

TEST(Stability, EveryDemoObjectSpawnedInOneSpot) {
  // A pile no scene may ask for (positions.cpp refuses it), built directly from the spec.
  auto w = makePile(R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":90},
    "amoebas":[{"x":0,"y":0,"radius":9,"player":true}],
    "platelets":[{}],"agar":[{}],"rigidCells":[{"length":10}]})",
                    [](SceneSpec& s) {
                      s.platelets[0].at.assign(30, {0.0f, 0.0f});
                      s.agar[0].at.assign(30, {0.0f, 0.0f});
                      s.rigidCells[0].at.assign(3, {0.0f, 0.0f});
                    });
  // Objects born inside one another cannot keep their shapes (particles, links and kernels are
  // shoved out of place on the first step); what must hold is that nothing explodes: every
  // value finite, everything in the dish, energy bounded, the state buffer consistent.
  const int steps = int(10 / w->timeStep());
  for (int i = 0; i < steps; ++i) {
    w->setInput(b2Vec2(30, 0), PHAGO_BUTTON_MOVE);
    w->step(1);
    auto v = checkInvariants(*w);
    if (v && (v->invariant == "finite" || v->invariant == "inside the dish" || v->invariant == "bounded kinetic energy" ||
              v->invariant == "state buffer"))
      FAIL() << describe(*v) << " at step " << i;
  }
}

TEST(Stability, FarFromTheOriginBehavesLikeTheOriginal) {
  auto scene = [](float ox, float oy) {
    auto s = [&](float x, float y) { return "[" + std::to_string(x + ox) + "," + std::to_string(y + oy) + "]"; };
    return R"({"format":"phago-scene","version":1,"dish":{"x":)" + std::to_string(ox) + R"(,"y":)" + std::to_string(oy) +
           R"(,"width":100,"height":80},"amoebas":[{"x":)" + std::to_string(-20 + ox) + R"(,"y":)" + std::to_string(oy) +
           R"(,"radius":9,"player":true}],"platelets":[{"at":[)" + s(0, 0) + "," + s(12, 6) + "," + s(8, -10) +
           R"(]}],"agar":[{"at":[)" + s(-8, 2) + "]}]}";
  };
  auto near = makeWorld(scene(0, 0)), far = makeWorld(scene(10000, 10000));
  runChecked(*far, 10, [&](int, b2Vec2& g, uint32_t& b) {
    g = b2Vec2(10030, 10005);
    b = PHAGO_BUTTON_MOVE;
  });
  runChecked(*near, 10, [&](int, b2Vec2& g, uint32_t& b) {
    g = b2Vec2(30, 5);
    b = PHAGO_BUTTON_MOVE;
  });
  const b2Vec2 d = far->player()->centroid() - b2Vec2(10000, 10000) - near->player()->centroid();
  // float32 has about 1 mm of resolution at 10,000 units; the crawl may differ by a little more.
  EXPECT_LT(d.Length(), 1.5f) << "far (" << far->player()->centroid().x << ") vs near (" << near->player()->centroid().x << ")";
  EXPECT_EQ(far->player()->consumedAgar + far->agar().size(), near->player()->consumedAgar + near->agar().size());
}

TEST(Stability, AiPlayAtEveryLevel) {
  // The short version of the soak (scripts/soak.sh runs 30 simulated minutes per level).
  for (const QualitySpec& q : levels()) {
    SCOPED_TRACE("quality " + q.name);
    auto w = makeWorld(readScene("demo"), 9);
    std::string error;
    ASSERT_TRUE(w->setQuality(q, error)) << error;
    Wanderer ai(9, w->dish().min, w->dish().max);
    runChecked(*w, 30, [&](int i, b2Vec2& g, uint32_t& b) {
      g = ai.goal(w->player()->centroid(), w->timeStep());
      b = PHAGO_BUTTON_MOVE | ((i / 600) % 3 == 2 ? PHAGO_BUTTON_CONSUME : 0);
    });
  }
}

TEST(Stability, AiPlayThatDividesAndFusesAtEveryLevel) {
  // The seeded AI presses split every two seconds; the sisters fuse again a few seconds after.
  for (const QualitySpec& q : levels()) {
    SCOPED_TRACE("quality " + q.name);
    std::string scene = readScene("demo");
    scene = scene.substr(0, scene.rfind('}')) + R"(,"division":{"fuseAfter":3}})";
    auto w = makeWorld(scene, 9);
    std::string error;
    ASSERT_TRUE(w->setQuality(q, error)) << error;
    Wanderer ai(9, w->dish().min, w->dish().max);
    const int every = int(2 / w->timeStep());
    uint32_t divided = 0, fused = 0;
    runChecked(*w, 20, [&](int i, b2Vec2& g, uint32_t& b) {
      for (const Event& e : w->events()) divided += e.type == EventType::Divided, fused += e.type == EventType::Fused;
      g = ai.goal(w->player()->centroid(), w->timeStep());
      b = PHAGO_BUTTON_MOVE | (i % every == 1 ? PHAGO_BUTTON_SPLIT : 0) | ((i / 600) % 3 == 2 ? PHAGO_BUTTON_CONSUME : 0);
    });
    EXPECT_GE(divided, 2u);
    EXPECT_GE(fused, 1u);
    EXPECT_EQ(w->absorption().improperEntries(), 0u);
  }
}
