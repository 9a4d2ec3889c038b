// libFuzzer target: any bytes as a scene. The loader must refuse or accept without crashing;
// a refusal is one of the documented statuses with a message; an accepted scene stays within
// its budget (budget.h) as built, and builds and steps.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "budget.h"
#include "phago.h"
#include "scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const char* text = reinterpret_cast<const char*>(data);
  const int32_t world = phago_world_create(text, uint32_t(size), 7);
  if (world <= 0) {
    if (world != PHAGO_E_SCENE && world != PHAGO_E_LIMIT && world != PHAGO_E_INVALID_ARGUMENT) std::abort();
    if (std::strlen(phago_last_error()) == 0) std::abort();
    return 0;
  }
  const phago::SceneResult parsed = phago::parseScene(text, uint32_t(size));
  const phago::BudgetCheck budget = phago::checkBudget(parsed.scene, phago::QualitySpec{});
  if (!parsed.ok || !budget.ok || budget.total.bytes > phago::kBudget.maxBytes ||
      budget.total.work > phago::kBudget.maxWork)
    std::abort();
  phago_world_set_input(world, 5, 5, PHAGO_BUTTON_MOVE);
  phago_world_step(world, 3);
  phago_world_destroy(world);
  return 0;
}
