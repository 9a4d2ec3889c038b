// What a Box2D body belongs to, kept in its user data as (kind << 24 | object id), so contact
// handling can find the object without a lookup table per body.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>

namespace phago {

enum class Kind : uint32_t { None = 0, Chain = 1, Platelet = 2, Agar = 3, RigidCell = 4, Wall = 5, Bacterium = 6 };

inline void tag(b2Body* body, Kind kind, uint32_t id) {
  body->SetUserData(reinterpret_cast<void*>(uintptr_t(uint32_t(kind) << 24 | (id & 0xffffffu))));
}
inline Kind kindOf(const b2Body* body) {
  return Kind(uint32_t(reinterpret_cast<uintptr_t>(body->GetUserData())) >> 24);
}
inline uint32_t idOf(const b2Body* body) {
  return uint32_t(reinterpret_cast<uintptr_t>(body->GetUserData())) & 0xffffffu;
}

// Where an absorbable object stands in the absorption process (thesis 3.1.3, 3.3.1).
enum class Stage : uint32_t { Free = 0, Absorbing = 1, Absorbed = 2, Consuming = 3 };

// What agar and rigid cells share as objects a cell can take in.
struct Absorbable {
  Stage stage = Stage::Free;
  uint32_t owner = 0; // amoeba id from the start of absorption until consumed or released
  bool improperlyInside = false;
};

} // namespace phago
