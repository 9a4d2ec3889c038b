#include <cctype>

#include "greedy_player.h"
#include "test_support.h"

using namespace phago;
using namespace phago::test;

namespace {
SceneResult parse(const std::string& json) { return parseScene(json.data(), uint32_t(json.size())); }
} // namespace

TEST(Scene, DemoSceneIsValidAndBuildsWhatItLists) {
  SceneResult r = parse(readScene("demo"));
  ASSERT_TRUE(r.ok) << r.error;
  auto world = makeWorld(readScene("demo"));
  EXPECT_EQ(world->amoebas().size(), 1u);
  EXPECT_EQ(int(world->platelets().size()), r.scene.platelets[0].count);
  EXPECT_EQ(int(world->agar().size()), r.scene.agar[0].count);
}

TEST(Scene, SameSeedSameWorldOtherSeedOtherWorld) {
  auto a = makeWorld(readScene("demo"), 5), b = makeWorld(readScene("demo"), 5), c = makeWorld(readScene("demo"), 6);
  EXPECT_EQ(a->state(), b->state());
  EXPECT_NE(a->state(), c->state());
  for (int i = 0; i < 30; ++i) {
    a->setInput(b2Vec2(10, 10), PHAGO_BUTTON_MOVE);
    b->setInput(b2Vec2(10, 10), PHAGO_BUTTON_MOVE);
    a->step(2);
    b->step(2);
  }
  EXPECT_EQ(a->state(), b->state());
}

struct BadScene {
  const char* json;
  const char* error;
  bool limit;
};

class SceneRejects : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneRejects, WithAnErrorNamingTheField) {
  SceneResult r = parse(GetParam().json);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, GetParam().error);
  EXPECT_EQ(r.limit, GetParam().limit);
}

#define HEAD R"({"format":"phago-scene","version":1,)"
INSTANTIATE_TEST_SUITE_P(
    Scene, SceneRejects,
    ::testing::Values(
        BadScene{"{", "scene: (document): not valid JSON", false},
        BadScene{"[]", "scene: : must be an object", false},
        BadScene{R"({"format":"other","version":1})", "scene: format: must be \"phago-scene\"", false},
        BadScene{R"({"format":"phago-scene","version":2})",
                 "scene: version: must be 1 (the only scene format version this core reads)", false},
        BadScene{HEAD R"("colour":1})", "scene: colour: unknown field", false},
        BadScene{HEAD R"("platelets":[{"count":-1}]})",
                 "scene: platelets[0].count: must be an integer between 0 and 5000", false},
        BadScene{HEAD R"("platelets":[{"count":1000000}]})",
                 "scene: platelets[0].count: must be an integer between 0 and 5000", true},
        BadScene{HEAD R"("platelets":[{"count":"ten"}]})", "scene: platelets[0].count: must be an integer", false},
        BadScene{HEAD R"("platelets":[{"count":2.5}]})", "scene: platelets[0].count: must be an integer", false},
        BadScene{HEAD R"("platelets":{}})", "scene: platelets: must be an array", false},
        BadScene{HEAD R"("physics":{"timeStep":0}})", "scene: physics.timeStep: must be between 0.001 and 0.1",
                 false},
        BadScene{HEAD R"("amoebas":[{"radius":9,"chain":{"linkSpacing":1.6}}]})",
                 "scene: amoebas[0].chain.linkSpacing: must be below twice linkRadius so neighbouring circles "
                 "overlap",
                 false},
        BadScene{HEAD R"("amoebas":[{"x":1000}]})", "scene: amoebas[0]: lies outside the dish", false},
        BadScene{HEAD R"("amoebas":[{"player":true},{"player":true,"x":20}]})",
                 "scene: amoebas: at most one amoeba may be the player", false},
        BadScene{HEAD R"("agar":[{"at":[[1,"x"]]}]})", "scene: agar[0].at[0]: must be [x, y]", false},
        BadScene{HEAD R"("agar":[{"radius":[2,1]}]})",
                 "scene: agar[0].radius: must be [min, max] with 0.1 <= min <= max <= 5", false},
        BadScene{HEAD R"("microscope":{"zoom":2}})", "scene: microscope.zoom: unknown field", false},
        BadScene{HEAD R"("microscope":{"micrometresPerUnit":0}})",
                 "scene: microscope.micrometresPerUnit: must be between 0.001 and 10000", false},
        BadScene{HEAD R"("microscope":{"timeFactor":-30}})",
                 "scene: microscope.timeFactor: must be between 0.001 and 10000", false},
        BadScene{HEAD R"("agar":[{"count":1}],"microscope":{"names":{"agar":["bacterium","alga"]}}})",
                 "scene: microscope.names.agar: has 2 names for 1 entries of agar: give one name per entry", false},
        BadScene{HEAD R"("agar":[{"count":1}],"microscope":{"names":{"agar":[""]}}})",
                 "scene: microscope.names.agar[0]: must be a name of 1 to 80 bytes", false},
        BadScene{HEAD R"("bacteria":[{"count":1}],"microscope":{"names":{"bacteria":[]}}})",
                 "scene: microscope.names.bacteria: has 0 names for 1 entries of bacteria: give one name per entry", false},
        BadScene{HEAD R"("microscope":{"names":{"cells":[]}}})", "scene: microscope.names.cells: unknown field",
                 false}),
    // Test names from the expected message, so ctest lists what each case checks.
    [](const ::testing::TestParamInfo<BadScene>& info) {
      std::string name;
      for (const char* c = info.param.error + 7; *c; ++c) name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
      return name.substr(0, 60) + "_" + std::to_string(info.index);
    });

TEST(Scene, MicroscopeBlockGivesScaleTimeLapseAndOneNamePerEntry) {
  SceneResult r = parse(HEAD R"("agar":[{"count":1},{"count":2}],"microscope":{"micrometresPerUnit":0.65,"timeFactor":30,)"
                             R"("names":{"agar":["bacterium","platelet"]}}})");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_FLOAT_EQ(r.scene.microscope.micrometresPerUnit, 0.65f);
  EXPECT_FLOAT_EQ(r.scene.microscope.timeFactor, 30);
  EXPECT_EQ(r.scene.microscope.agar, (std::vector<std::string>{"bacterium", "platelet"}));
  EXPECT_TRUE(r.scene.microscope.amoebas.empty());
  SceneResult rods = parse(HEAD R"("bacteria":[{"count":2}],"microscope":{"names":{"bacteria":["Staphylococcus aureus"]}}})");
  ASSERT_TRUE(rods.ok) << rods.error;
  EXPECT_EQ(rods.scene.microscope.bacteria, (std::vector<std::string>{"Staphylococcus aureus"}));
  SceneResult none = parse(HEAD R"("agar":[{"count":1}]})");
  ASSERT_TRUE(none.ok) << none.error;
  EXPECT_FLOAT_EQ(none.scene.microscope.micrometresPerUnit, 1);
  EXPECT_FLOAT_EQ(none.scene.microscope.timeFactor, 1);
}

TEST(Scene, EveryShippedSceneDeclaresItsScaleAndNamesEveryEntry) {
  for (const char* name : {"demo", "game", "zoo", "blood-film", "pond-drop", "chase"}) {
    const std::string text = readScene(name);
    SceneResult r = parse(text);
    ASSERT_TRUE(r.ok) << name << ": " << r.error;
    EXPECT_NE(text.find("\"micrometresPerUnit\""), std::string::npos) << name;
    EXPECT_NE(text.find("\"timeFactor\""), std::string::npos) << name;
    const MicroscopeSpec& m = r.scene.microscope;
    EXPECT_EQ(m.amoebas.size(), r.scene.amoebas.size()) << name;
    EXPECT_EQ(m.platelets.size(), r.scene.platelets.size()) << name;
    EXPECT_EQ(m.agar.size(), r.scene.agar.size()) << name;
    EXPECT_EQ(m.rigidCells.size(), r.scene.rigidCells.size()) << name;
    EXPECT_EQ(m.bacteria.size(), r.scene.bacteria.size()) << name;
  }
}

TEST(Scene, ObjectsThatDoNotFitAreAnErrorNotACrash) {
  std::string error;
  auto scene = parseOrFail(HEAD R"("dish":{"width":20,"height":20},"platelets":[{"count":50}]})");
  auto world = World::create(scene, 1, error);
  EXPECT_FALSE(world);
  EXPECT_EQ(error, "scene: platelets[0].count: only 1 of 50 fit in the dish");
}

TEST(Scene, NativeBuildPlacesTheDemoWorldAsTheWasmBuildDoes) {
  // wasm/tests/js/c_api.test.ts expects the same numbers from the wasm build. Function
  // arguments are evaluated in different orders by g++ and em++, so the core never draws two
  // random numbers within one expression.
  auto world = makeWorld(readScene("demo"), 1);
  const b2Vec2 p = world->platelets()[0]->kernel()->GetPosition();
  EXPECT_FLOAT_EQ(p.x, -66.8835907f);
  EXPECT_FLOAT_EQ(p.y, 24.2650375f);

}

TEST(Scene, StateHashCoversTheWholeBufferAndRepeatsForTheSameInputs) {
  auto a = makeWorld(readScene("demo"), 3), b = makeWorld(readScene("demo"), 3);
  for (int i = 0; i < 20; ++i) {
    for (World* w : {a.get(), b.get()}) {
      w->setInput(b2Vec2(-40, float(i)), PHAGO_BUTTON_MOVE);
      w->step(3);
    }
    ASSERT_EQ(a->state()[layout::header::kHash], b->state()[layout::header::kHash]);
  }
  std::vector<uint32_t> words = a->state();
  const uint32_t hash = words[layout::header::kHash];
  words[layout::header::kHash] = 0;
  uint32_t h = 2166136261u;
  for (uint32_t w : words)
    for (int k = 0; k < 4; ++k) h = (h ^ ((w >> (8 * k)) & 0xffu)) * 16777619u;
  EXPECT_EQ(hash, h);
  a->setInput(b2Vec2(-40, 0.001f), PHAGO_BUTTON_MOVE);
  a->step(1);
  b->setInput(b2Vec2(-40, 0), PHAGO_BUTTON_MOVE);
  b->step(1);
  EXPECT_NE(a->state()[layout::header::kHash], b->state()[layout::header::kHash]) << "a different input must change the hash";
}

TEST(Scene, TunablesWrittenOutAtTheirDefaultsBuildTheSameWorld) {
  // Every number moved from the code into the spec, given explicitly at its documented default.
  const std::string tunables = R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":90,"friction":0.3},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true,"chain":{"friction":0.1},"cytoplasm":{"growthPerStep":6}}],
    "platelets":[{"count":6,"friction":0.2}],"agar":[{"count":12,"friction":0.2}],
    "rigidCells":[{"count":2,"length":[8,10],"friction":0.2}],"absorption":{"rigidPullRate":4,"growth":5},
    "wander":{"interval":[3,8],"arrival":2}})";
  const std::string plain = R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":90},
    "amoebas":[{"x":-20,"y":0,"radius":9,"player":true}],
    "platelets":[{"count":6}],"agar":[{"count":12}],"rigidCells":[{"count":2,"length":[8,10]}],"absorption":{"growth":5}})";
  std::string restless = tunables;
  restless.replace(restless.find(R"("interval":[3,8])"), 16, R"("interval":[1,2])");
  auto a = makeWorld(tunables, 3), b = makeWorld(plain, 3), c = makeWorld(restless, 3);
  for (int i = 0; i < 600; ++i) {
    for (World* w : {a.get(), b.get(), c.get()}) {
      bench::greedyInput(*w);
      w->step(1);
    }
  }
  EXPECT_EQ(a->state(), b->state());
  EXPECT_NE(a->state(), c->state()) << "the fields are read, not ignored";
}

TEST(Scene, TunablesAreRangeChecked) {
  auto error = [](const std::string& body) {
    const std::string json = R"({"format":"phago-scene","version":1,)" + body + "}";
    return parseScene(json.data(), uint32_t(json.size())).error;
  };
  EXPECT_EQ(error(R"("dish":{"friction":-1})"), "scene: dish.friction: must be between 0 and 10");
  EXPECT_EQ(error(R"("wander":{"interval":[8,3]})"), "scene: wander.interval: must be [min, max] with 0.05 <= min <= max <= 600");
  EXPECT_EQ(error(R"("wander":{"pause":1})"), "scene: wander.pause: unknown field");
  EXPECT_EQ(error(R"("absorption":{"rigidPullRate":0})"), "scene: absorption.rigidPullRate: must be between 0.1 and 100");
  EXPECT_EQ(error(R"("absorption":{"agarYield":-1})"), "scene: absorption.agarYield: must be between 0 and 100");
  const std::string level = R"({"name":"x","detailHysteresis":0.5})";
  EXPECT_EQ(parseQuality(level.data(), uint32_t(level.size())).error,
            "quality: detailHysteresis: must be between 1 and 4");
}
