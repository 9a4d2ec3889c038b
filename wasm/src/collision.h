// Collision categories: who touches whom. One table, so every object agrees.
#pragma once
#include <cstdint>

namespace phago {

enum Category : uint16_t {
  kWall = 1u << 0,
  kChain = 1u << 1,      // amoeba chain circles
  kSatellite = 1u << 2,  // soft-body outer ring
  kKernel = 1u << 3,
  kInterlayer = 1u << 4, // platelet stiffening disc: touches its ring, never its kernel
  kAgar = 1u << 5,
  kBacterium = 1u << 6,
};

constexpr uint16_t kEverything = 0xffff;

} // namespace phago
