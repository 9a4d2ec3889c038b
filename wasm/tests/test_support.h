// Shared helpers for the core's tests: scenes from files or inline JSON.
#pragma once
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "phago.h"
#include "quality.h"
#include "scene.h"
#include "world.h"

namespace phago::test {

// Where the checkout keeps its data files (defined in test_paths.cpp).
namespace paths {
extern const char* const scenes;     // public/scenes
extern const char* const testScenes; // tests/scenes
extern const char* const golden;     // tests/golden
extern const char* const quality;    // public/quality.json
} // namespace paths

// A playable scene (public/scenes) or a test fixture (tests/scenes), by name.
inline std::string readScene(const std::string& name) {
  std::ifstream in(std::string(paths::scenes) + "/" + name + ".json");
  if (!in) in.open(std::string(paths::testScenes) + "/" + name + ".json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline SceneSpec parseOrFail(const std::string& json) {
  SceneResult r = parseScene(json.data(), uint32_t(json.size()));
  EXPECT_TRUE(r.ok) << r.error;
  return r.scene;
}

// A test cannot go on without its world: failing to build one ends the test (GoogleTest reports
// the exception) rather than crashing on a null world.
inline std::unique_ptr<World> makeWorld(const std::string& json, uint32_t seed = 1) {
  SceneResult r = parseScene(json.data(), uint32_t(json.size()));
  if (!r.ok) throw std::runtime_error(r.error);
  std::string error;
  auto w = World::create(r.scene, seed, error);
  if (!w) throw std::runtime_error(error);
  return w;
}

// A world from a spec the validator refuses (positions.cpp: piles of overlapping objects), built
// directly: the physics must survive piles even though no scene may ask for one.
inline std::unique_ptr<World> makePile(const std::string& json, const std::function<void(SceneSpec&)>& pile,
                                       uint32_t seed = 1) {
  SceneResult r = parseScene(json.data(), uint32_t(json.size()));
  if (!r.ok) throw std::runtime_error(r.error);
  pile(r.scene);
  std::string error;
  auto w = World::create(r.scene, seed, error);
  if (!w) throw std::runtime_error(error);
  return w;
}

// A bare dish with one player amoeba at the origin, for tests that need nothing else.
inline std::string lonePlayerScene(const std::string& extra = "") {
  return R"({"format":"phago-scene","version":1,"dish":{"width":120,"height":120},
    "amoebas":[{"x":0,"y":0,"radius":9,"player":true,"speed":4}])" +
         extra + "}";
}

// The player amoeba at (-50, 0) of a 160 x 80 dish with a line of `pellets` agar pellets ahead of
// it, 3.5 apart from (-30, 0), to crawl along eating; `extra` goes after the agar.
inline std::string agarLineScene(int pellets, const std::string& extra = "") {
  std::string at = "[";
  for (int i = 0; i < pellets; ++i) at += (i ? "," : "") + std::string("[") + std::to_string(-30 + 3.5 * i) + ",0]";
  at += "]";
  return R"({"format":"phago-scene","version":1,"dish":{"width":160,"height":80},
    "amoebas":[{"x":-50,"y":0,"radius":9,"player":true,"speed":4}],
    "agar":[{"at":)" +
         at + R"(,"radius":0.7}])" + extra + "}";
}

// The quality levels of public/quality.json, in file order.
inline std::vector<QualitySpec> levels() {
  std::ifstream in(paths::quality);
  std::stringstream text;
  text << in.rdbuf();
  const auto file = nlohmann::json::parse(text.str(), nullptr, false);
  std::vector<QualitySpec> out;
  for (const auto& level : file["levels"]) {
    const std::string s = level.dump();
    QualityResult q = parseQuality(s.data(), uint32_t(s.size()));
    EXPECT_TRUE(q.ok) << q.error;
    out.push_back(q.quality);
  }
  return out;
}

} // namespace phago::test
