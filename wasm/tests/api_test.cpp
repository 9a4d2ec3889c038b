// Every C API function against bad input: NaN, infinities, negatives, zero, huge values, null
// pointers, unknown and destroyed handles, calls out of order. Each returns a status and a
// message; none crashes or changes the world.
#include <cmath>
#include <cstring>
#include <limits>

#include "phago.h"
#include "test_support.h"

using namespace phago::test;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

int32_t create(const std::string& json, uint32_t seed = 1) {
  return phago_world_create(json.data(), uint32_t(json.size()), seed);
}

std::vector<uint32_t> stateOf(int32_t w) {
  const uint32_t* s = phago_world_state(w);
  return std::vector<uint32_t>(s, s + s[phago::layout::header::kTotalWords]);
}

std::string lastError() { return phago_last_error(); }

} // namespace

TEST(CApi, RefusedCallsChangeNothing) {
  const int32_t w = create(readScene("demo"));
  ASSERT_GT(w, 0);
  EXPECT_EQ(phago_world_step(w, 2), PHAGO_OK);
  const auto before = stateOf(w);
  const float bad[] = {kNaN, kInf, -kInf, 1e8f, -1e8f};
  for (float v : bad) {
    EXPECT_EQ(phago_world_set_input(w, v, 0, PHAGO_BUTTON_MOVE), PHAGO_E_INVALID_ARGUMENT) << v;
    EXPECT_EQ(phago_world_set_input(w, 0, v, PHAGO_BUTTON_MOVE), PHAGO_E_INVALID_ARGUMENT) << v;
    EXPECT_EQ(phago_world_set_view(w, v, 0, 10, 10), PHAGO_E_INVALID_ARGUMENT) << v;
    EXPECT_EQ(phago_world_set_view(w, 0, 0, v, 10), PHAGO_E_INVALID_ARGUMENT) << v;
  }
  EXPECT_EQ(phago_world_set_view(w, 0, 0, 0, 10), PHAGO_E_INVALID_ARGUMENT);
  EXPECT_EQ(phago_world_set_view(w, 0, 0, -5, 10), PHAGO_E_INVALID_ARGUMENT);
  EXPECT_EQ(lastError(), "view half extents must be positive and at most 1e7");
  EXPECT_EQ(phago_world_set_input(w, 0, 0, 0xffffffffu), PHAGO_E_INVALID_ARGUMENT);
  for (int32_t steps : {-1, -1000, 17, 1 << 30}) EXPECT_EQ(phago_world_step(w, steps), PHAGO_E_INVALID_ARGUMENT);
  EXPECT_EQ(phago_world_set_quality(w, nullptr, 5), PHAGO_E_INVALID_ARGUMENT);
  for (const char* q : {"", "[]", "{\"substeps\":-1}", "{\"substeps\":1e9}", "{\"particleScale\":\"big\"}",
                        "{\"platelet\":\"cube\"}", "{\"unknown\":1}", "{\"linkScale\":1.9}"}) {
    EXPECT_EQ(phago_world_set_quality(w, q, uint32_t(strlen(q))), PHAGO_E_INVALID_ARGUMENT) << q;
    EXPECT_NE(lastError(), "") << q;
  }
  EXPECT_EQ(stateOf(w), before) << "a refused call changed the world";
  EXPECT_EQ(phago_world_step(w, 0), PHAGO_OK);
  EXPECT_EQ(stateOf(w), before) << "zero steps rewrite the same state";
  EXPECT_EQ(phago_world_destroy(w), PHAGO_OK);
}

TEST(CApi, UnknownAndDestroyedHandlesAreRefusedEverywhere) {
  const int32_t w = create(readScene("demo"));
  ASSERT_EQ(phago_world_destroy(w), PHAGO_OK);
  const char level[] = "{\"substeps\":1}";
  for (int32_t h : {w, 0, -1, std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max()}) {
    EXPECT_EQ(phago_world_destroy(h), PHAGO_E_UNKNOWN_HANDLE);
    EXPECT_EQ(phago_world_step(h, 1), PHAGO_E_UNKNOWN_HANDLE);
    EXPECT_EQ(phago_world_set_input(h, 0, 0, 0), PHAGO_E_UNKNOWN_HANDLE);
    EXPECT_EQ(phago_world_set_quality(h, level, uint32_t(sizeof level - 1)), PHAGO_E_UNKNOWN_HANDLE);
    EXPECT_EQ(phago_world_set_view(h, 0, 0, 1, 1), PHAGO_E_UNKNOWN_HANDLE);
    EXPECT_EQ(phago_world_state(h), nullptr);
    EXPECT_EQ(lastError(), "unknown world handle " + std::to_string(h));
  }
}

TEST(CApi, ScenesAreRefusedWithTheRightStatus) {
  EXPECT_EQ(phago_world_create(nullptr, 10, 1), PHAGO_E_INVALID_ARGUMENT);
  EXPECT_EQ(create(""), PHAGO_E_SCENE);
  EXPECT_EQ(create(R"({"format":"phago-scene","version":1,"platelets":[{"count":1000000}]})"), PHAGO_E_LIMIT);
  EXPECT_EQ(lastError(), "scene: platelets[0].count: must be an integer between 0 and 5000");
  std::string huge(5u << 20, ' ');
  EXPECT_EQ(phago_world_create(huge.data(), uint32_t(huge.size()), 1), PHAGO_E_LIMIT);
  EXPECT_EQ(lastError(), "scene: (document): larger than 4194304 bytes");
  // A length shorter than the text reads only that many bytes.
  const std::string demo = readScene("demo");
  EXPECT_EQ(phago_world_create(demo.data(), 10, 1), PHAGO_E_SCENE);
}

TEST(CApi, CallsInAnyOrderWork) {
  // Input, view and quality before any step; state before any step; steps of zero.
  const int32_t w = create(readScene("demo"));
  ASSERT_NE(phago_world_state(w), nullptr);
  const char level[] = "{\"substeps\":2,\"detailDistance\":5}";
  EXPECT_EQ(phago_world_set_quality(w, level, uint32_t(sizeof level - 1)), PHAGO_OK);
  EXPECT_EQ(phago_world_set_view(w, 0, 0, 5, 5), PHAGO_OK);
  EXPECT_EQ(phago_world_set_input(w, 1, 1, PHAGO_BUTTON_CONSUME), PHAGO_OK);
  EXPECT_EQ(phago_world_step(w, 0), PHAGO_OK);
  EXPECT_EQ(phago_world_step(w, PHAGO_MAX_STEPS_PER_CALL), PHAGO_OK);
  EXPECT_EQ(phago_world_state(w)[4], uint32_t(PHAGO_MAX_STEPS_PER_CALL));
  EXPECT_EQ(phago_world_destroy(w), PHAGO_OK);
  EXPECT_EQ(phago_world_destroy(w), PHAGO_E_UNKNOWN_HANDLE);
}

TEST(CApi, HandlesAreReusedWithoutAliasingStaleOnes) {
  const int32_t first = create(readScene("demo"));
  ASSERT_EQ(phago_world_destroy(first), PHAGO_OK);
  // Far more worlds over time than may live at once.
  for (int i = 0; i < 1500; ++i) {
    const int32_t w = create(R"({"format":"phago-scene","version":1})");
    ASSERT_GT(w, 0) << "create " << i << ": " << lastError();
    ASSERT_NE(w, first);
    ASSERT_EQ(phago_world_destroy(w), PHAGO_OK);
  }
  const int32_t again = create(readScene("demo"));
  EXPECT_NE(again, first);
  EXPECT_EQ(phago_world_step(first, 1), PHAGO_E_UNKNOWN_HANDLE) << "a stale handle must not reach the new world";
  EXPECT_EQ(phago_world_step(again, 1), PHAGO_OK);
  phago_world_destroy(again);
}
