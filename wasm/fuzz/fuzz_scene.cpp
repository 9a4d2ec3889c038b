// libFuzzer target: any bytes as a scene. The loader must refuse or accept without crashing,
// and an accepted scene must build and step.
#include <cstdint>
#include <string>

#include "phago.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const int32_t world = phago_world_create(reinterpret_cast<const char*>(data), uint32_t(size), 7);
  if (world > 0) {
    phago_world_set_input(world, 5, 5, PHAGO_BUTTON_MOVE);
    phago_world_step(world, 3);
    phago_world_destroy(world);
  }
  return 0;
}
