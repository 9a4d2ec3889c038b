// libFuzzer target: random sequences of C API calls with random arguments on a small world.
// Every call must return a status and leave the world usable; nothing may crash or leak.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "phago.h"

namespace {

const char kScene[] = R"({"format":"phago-scene","version":1,"dish":{"width":60,"height":50},
  "amoebas":[{"x":-10,"y":0,"radius":6,"player":true}],"platelets":[{"count":4,"keepClear":9}],
  "agar":[{"count":5}],"rigidCells":[{"count":1,"length":7}],"division":{"minArea":20,"fuseAfter":0.5}})";

struct Bytes {
  const uint8_t* p;
  size_t n;
  uint8_t u8() { return n ? (--n, *p++) : 0; }
  uint32_t u32() { return uint32_t(u8()) | uint32_t(u8()) << 8 | uint32_t(u8()) << 16 | uint32_t(u8()) << 24; }
  float f32() {
    // Mostly ordinary values, sometimes the awkward ones.
    switch (u8() % 8) {
    case 0: return std::numeric_limits<float>::quiet_NaN();
    case 1: return std::numeric_limits<float>::infinity();
    case 2: return -1e30f;
    case 3: return 0;
    default: {
      const uint32_t bits = u32();
      float f;
      std::memcpy(&f, &bits, 4);
      return std::isfinite(f) ? std::fmod(f, 200.0f) : 1;
    }
    }
  }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in{data, size};
  std::vector<int32_t> worlds;
  for (int calls = 0; calls < 64 && in.n > 0; ++calls) {
    const int32_t any = worlds.empty() ? int32_t(in.u32()) : worlds[in.u8() % worlds.size()];
    const int32_t handle = in.u8() % 5 == 0 ? int32_t(in.u32()) : any;
    switch (in.u8() % 8) {
    case 0:
      if (worlds.size() < 3) {
        const int32_t w = phago_world_create(kScene, uint32_t(sizeof kScene - 1), in.u32());
        if (w > 0) worlds.push_back(w);
      }
      break;
    case 1: phago_world_set_input(handle, in.f32(), in.f32(), in.u32() % 16); break; // bit 8 is unknown
    case 2: phago_world_step(handle, int32_t(in.u8() % 20) - 2); break;
    case 3: {
      const std::string level = "{\"substeps\":" + std::to_string(in.u8() % 4) +
                                ",\"particleScale\":" + std::to_string(0.4 + (in.u8() % 20) * 0.1) +
                                ",\"linkScale\":" + std::to_string(0.8 + (in.u8() % 8) * 0.05) + "}";
      if (phago_world_set_quality(handle, level.c_str(), uint32_t(level.size())) == PHAGO_OK) {
        // The same level again, with no step between, changes nothing (LiquidFun's lazy particle
        // destruction once let a second change count the particles the first had removed).
        const uint32_t* s = phago_world_state(handle);
        // Header word 14: particles; table entry 0, word 1: vertices (chain links among them).
        const uint32_t particles = s[14], vertices = s[16 + 1];
        if (phago_world_set_quality(handle, level.c_str(), uint32_t(level.size())) != PHAGO_OK) __builtin_trap();
        s = phago_world_state(handle);
        if (s[14] != particles || s[16 + 1] != vertices) __builtin_trap();
      }
      break;
    }
    case 4: phago_world_set_view(handle, in.f32(), in.f32(), in.f32(), in.f32()); break;
    case 5: {
      const uint32_t* s = phago_world_state(handle);
      if (s && s[0] != PHAGO_STATE_MAGIC) __builtin_trap();
      break;
    }
    case 6:
      if (phago_world_destroy(handle) == PHAGO_OK)
        for (auto it = worlds.begin(); it != worlds.end(); ++it)
          if (*it == handle) {
            worlds.erase(it);
            break;
          }
      break;
    default: phago_last_error(); break;
    }
  }
  for (int32_t w : worlds) phago_world_destroy(w);
  return 0;
}
