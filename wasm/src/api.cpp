// The flat C API (include/phago.h): handles, argument checks and the last error.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "budget.h"
#include "phago.h"
#include "quality.h"
#include "scene.h"
#include "world.h"

namespace {

using phago::World;

std::string g_error;
// A handle is a slot and the slot's generation: (generation << 16) | (slot + 1). Slots are
// reused after destroy with the next generation; a slot whose generation is used up is retired,
// never reused, so a stale handle is unknown, never another world. After 65,535 slots x 32,767
// generations (2.1e9 worlds created) creation fails with PHAGO_E_LIMIT.
struct Slot {
  std::unique_ptr<World> world;
  int32_t generation = 0;
  double bytes = 0; // the world's estimated heap (budget.h)
};
std::vector<Slot> g_slots;
constexpr size_t kMaxWorlds = 1024; // alive at once
constexpr size_t kMaxSlots = 0xffff;
constexpr int32_t kMaxGeneration = 0x7fff;
size_t g_alive = 0;
double g_bytes = 0; // estimated heap of every world alive

std::string megabytes(double bytes) { return std::to_string(int64_t(bytes / (1 << 20))) + " MB"; }

int32_t fail(phago_status status, std::string message) {
  g_error = std::move(message);
  return status;
}

World* find(int32_t handle) {
  if (handle <= 0) return nullptr;
  const size_t slot = size_t(handle & 0xffff) - 1;
  if (slot >= g_slots.size() || g_slots[slot].generation != (handle >> 16)) return nullptr;
  return g_slots[slot].world.get();
}

int32_t unknown(int32_t handle) {
  return fail(PHAGO_E_UNKNOWN_HANDLE, "unknown world handle " + std::to_string(handle));
}

constexpr float kMaxCoordinate = 1e7f;

} // namespace

extern "C" {

uint32_t phago_api_version(void) { return PHAGO_API_VERSION; }

const char* phago_last_error(void) { return g_error.c_str(); }

int32_t phago_world_create(const char* scene_json, uint32_t length, uint32_t seed) {
  if (!scene_json) return fail(PHAGO_E_INVALID_ARGUMENT, "scene_json is null");
  if (g_alive >= kMaxWorlds) return fail(PHAGO_E_LIMIT, "more than " + std::to_string(kMaxWorlds) + " worlds alive");
  size_t slot = 0;
  while (slot < g_slots.size() && (g_slots[slot].world || g_slots[slot].generation == kMaxGeneration)) ++slot;
  if (slot >= kMaxSlots) return fail(PHAGO_E_LIMIT, "every world handle has been used");
  phago::SceneResult parsed = phago::parseScene(scene_json, length);
  if (!parsed.ok) return fail(parsed.limit ? PHAGO_E_LIMIT : PHAGO_E_SCENE, parsed.error);
  const double bytes = phago::checkBudget(parsed.scene, phago::QualitySpec{}).total.bytes;
  if (g_bytes + bytes > phago::kBudget.maxModuleBytes)
    return fail(PHAGO_E_LIMIT, "scene: budget: the worlds alive would need about " + megabytes(g_bytes + bytes) +
                                   " together, more than the " + megabytes(phago::kBudget.maxModuleBytes) +
                                   " all worlds of a module may use");
  std::string error;
  std::unique_ptr<World> world = World::create(parsed.scene, seed, error);
  if (!world) return fail(PHAGO_E_SCENE, error);
  if (slot == g_slots.size()) g_slots.emplace_back();
  Slot& s = g_slots[slot];
  s.world = std::move(world);
  s.generation += 1;
  s.bytes = bytes;
  ++g_alive;
  g_bytes += bytes;
  g_error.clear();
  return (s.generation << 16) | int32_t(slot + 1);
}

int32_t phago_world_destroy(int32_t handle) {
  if (!find(handle)) return unknown(handle);
  Slot& s = g_slots[size_t(handle & 0xffff) - 1];
  s.world.reset();
  --g_alive;
  g_bytes -= s.bytes;
  s.bytes = 0;
  return PHAGO_OK;
}

int32_t phago_world_set_input(int32_t handle, float goal_x, float goal_y, uint32_t buttons) {
  World* w = find(handle);
  if (!w) return unknown(handle);
  if (!std::isfinite(goal_x) || !std::isfinite(goal_y))
    return fail(PHAGO_E_INVALID_ARGUMENT, "goal must be finite");
  if (std::fabs(goal_x) > kMaxCoordinate || std::fabs(goal_y) > kMaxCoordinate)
    return fail(PHAGO_E_INVALID_ARGUMENT, "goal must be within 1e7 world units of the origin");
  if (buttons & ~(PHAGO_BUTTON_MOVE | PHAGO_BUTTON_CONSUME | PHAGO_BUTTON_SPLIT))
    return fail(PHAGO_E_INVALID_ARGUMENT, "unknown button bits " + std::to_string(buttons));
  w->setInput(b2Vec2(goal_x, goal_y), buttons);
  return PHAGO_OK;
}

int32_t phago_world_step(int32_t handle, int32_t steps) {
  World* w = find(handle);
  if (!w) return unknown(handle);
  if (steps < 0 || steps > PHAGO_MAX_STEPS_PER_CALL)
    return fail(PHAGO_E_INVALID_ARGUMENT,
                "steps must be between 0 and " + std::to_string(PHAGO_MAX_STEPS_PER_CALL));
  w->step(steps);
  return PHAGO_OK;
}

int32_t phago_world_set_quality(int32_t handle, const char* json, uint32_t length) {
  World* w = find(handle);
  if (!w) return unknown(handle);
  if (!json) return fail(PHAGO_E_INVALID_ARGUMENT, "quality_json is null");
  phago::QualityResult q = phago::parseQuality(json, length);
  if (!q.ok) return fail(PHAGO_E_INVALID_ARGUMENT, q.error);
  const phago::BudgetCheck budget = phago::checkBudget(w->scene(), q.quality);
  if (!budget.ok) return fail(PHAGO_E_LIMIT, "quality: " + budget.error);
  Slot& s = g_slots[size_t(handle & 0xffff) - 1];
  if (g_bytes - s.bytes + budget.total.bytes > phago::kBudget.maxModuleBytes)
    return fail(PHAGO_E_LIMIT, "quality: budget: the worlds alive would need more than the " +
                                   megabytes(phago::kBudget.maxModuleBytes) + " all worlds of a module may use");
  std::string error;
  if (!w->setQuality(q.quality, error)) return fail(PHAGO_E_INVALID_ARGUMENT, error);
  g_bytes += budget.total.bytes - s.bytes;
  s.bytes = budget.total.bytes;
  return PHAGO_OK;
}

int32_t phago_world_set_view(int32_t handle, float x, float y, float half_width, float half_height) {
  World* w = find(handle);
  if (!w) return unknown(handle);
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(half_width) || !std::isfinite(half_height))
    return fail(PHAGO_E_INVALID_ARGUMENT, "view must be finite");
  if (std::fabs(x) > kMaxCoordinate || std::fabs(y) > kMaxCoordinate)
    return fail(PHAGO_E_INVALID_ARGUMENT, "view centre must be within 1e7 world units of the origin");
  if (!(half_width > 0) || !(half_height > 0) || half_width > kMaxCoordinate || half_height > kMaxCoordinate)
    return fail(PHAGO_E_INVALID_ARGUMENT, "view half extents must be positive and at most 1e7");
  w->setView(b2Vec2(x, y), b2Vec2(half_width, half_height));
  return PHAGO_OK;
}

const uint32_t* phago_world_state(int32_t handle) {
  World* w = find(handle);
  if (!w) {
    unknown(handle);
    return nullptr;
  }
  return w->state().data();
}

} // extern "C"
