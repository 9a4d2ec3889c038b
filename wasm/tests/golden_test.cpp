// Golden hashes natively (tests/golden/*.json, scripts/golden.mjs, docs/replay.md): the native
// build replays every golden input log through the C API, one step per call as Node, Chromium and
// Firefox do, and must reach the same literal state hashes as the wasm build, at every checkpoint.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "phago.h"
#include "test_support.h"

namespace {

using nlohmann::json;

constexpr uint32_t kHashWord = 51;
constexpr const char* kRegenerate = "node scripts/golden.mjs";

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::filesystem::path> goldenFiles() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(phago::test::paths::golden))
    if (e.path().extension() == ".json") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string hex(uint32_t h) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", h);
  return text;
}

// Applies the log's entries of each step, then steps once (docs/replay.md); returns the hash at
// each wanted checkpoint and, last, at the final step, each after a step(0) as the recorder ends.
std::map<uint32_t, uint32_t> replay(const json& log, const std::vector<uint32_t>& checkpoints) {
  const std::string scene = readText(std::string(phago::test::paths::scenes) + "/" + log["scene"].get<std::string>() + ".json");
  const int32_t w = phago_world_create(scene.data(), uint32_t(scene.size()), log["seed"].get<uint32_t>());
  EXPECT_GT(w, 0) << phago_last_error();
  std::map<uint32_t, uint32_t> hashes;
  if (w <= 0) return hashes;
  const auto& entries = log["entries"];
  const uint32_t finalStep = log["final"]["step"].get<uint32_t>();
  size_t next = 0, nextCheckpoint = 0;
  for (uint32_t step = 0;; ++step) {
    for (; next < entries.size() && entries[next][1].get<uint32_t>() == step; ++next) {
      const json& e = entries[next];
      const std::string kind = e[0].get<std::string>();
      int32_t rc = PHAGO_E_INVALID_ARGUMENT;
      if (kind == "i") rc = phago_world_set_input(w, e[2].get<float>(), e[3].get<float>(), e[4].get<uint32_t>());
      if (kind == "v") rc = phago_world_set_view(w, e[2].get<float>(), e[3].get<float>(), e[4].get<float>(), e[5].get<float>());
      if (kind == "q") {
        const std::string level = e[2].dump();
        rc = phago_world_set_quality(w, level.data(), uint32_t(level.size()));
      }
      EXPECT_EQ(rc, PHAGO_OK) << kind << " at step " << step << ": " << phago_last_error();
    }
    if (step == finalStep) break;
    if (nextCheckpoint < checkpoints.size() && checkpoints[nextCheckpoint] == step) {
      phago_world_step(w, 0);
      hashes[step] = phago_world_state(w)[kHashWord];
      ++nextCheckpoint;
    }
    phago_world_step(w, 1);
  }
  phago_world_step(w, 0);
  hashes[finalStep] = phago_world_state(w)[kHashWord];
  phago_world_destroy(w);
  return hashes;
}

TEST(Golden, NativeBuildReachesTheWasmBuildsGoldenHashes) {
  const auto files = goldenFiles();
  ASSERT_GE(files.size(), 4u) << "no golden logs in " << phago::test::paths::golden;
  for (const auto& path : files) {
    const json log = json::parse(readText(path), nullptr, false);
    ASSERT_FALSE(log.is_discarded()) << path;
    std::map<uint32_t, uint32_t> expected;
    std::vector<uint32_t> steps;
    for (const auto& c : log["checkpoints"]) {
      steps.push_back(c[0].get<uint32_t>());
      expected[c[0].get<uint32_t>()] = c[1].get<uint32_t>();
    }
    expected[log["final"]["step"].get<uint32_t>()] = log["final"]["hash"].get<uint32_t>();
    const auto got = replay(log, steps);
    for (const auto& [step, hash] : expected) {
      const auto it = got.find(step);
      const uint32_t have = it == got.end() ? 0 : it->second;
      if (have == hash) continue;
      ADD_FAILURE() << "golden " << path.stem().string() << " (native): hash at step " << step << " is " << hex(have)
                    << ", expected " << hex(hash) << " (first differing checkpoint). If the physics changed on purpose, "
                    << "regenerate the golden hashes with `" << kRegenerate << "` and commit tests/golden/; otherwise "
                    << "the native build is not deterministic with the wasm build.";
      break;
    }
  }
}

}  // namespace
