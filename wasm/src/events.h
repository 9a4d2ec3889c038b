// Events raised during the steps of one phago_world_step call, copied into the state buffer.
#pragma once
#include <cstdint>
#include <vector>

namespace phago {

enum class EventType : uint32_t {
  ParticleLeaked = 1,
  AbsorptionStarted = 2,
  Absorbed = 3,
  Consumed = 4,
  ImproperEntry = 5,
  AbsorptionFailed = 6,
  Divided = 7, // subject: the daughter; cell: the cell it divided from
  Fused = 8,   // subject: the cell taken in (gone); cell: the cell that remains
  // Issue 17: one amoeba engulfing another (subject the prey, cell the engulfing one).
  EngulfingStarted = 9,
  Engulfed = 10,
  EngulfingFailed = 11,
};

// Object kinds as the state buffer names them.
enum class ObjectKind : uint32_t { None = 0, Agar = 1, RigidCell = 2, Particle = 3, Bacterium = 4, Amoeba = 5 };

struct Event {
  EventType type;
  uint32_t subject; // object id
  float x, y;
  ObjectKind kind = ObjectKind::None;
  float size = 0;     // the object's area (full size)
  uint32_t cell = 0;  // the amoeba involved
};

using EventList = std::vector<Event>;

} // namespace phago
