// Events raised during the steps of one phago_world_step call, copied into the state buffer.
#pragma once
#include <cstdint>
#include <vector>

namespace phago {

enum class EventType : uint32_t {
  ParticleLeaked = 1,
};

struct Event {
  EventType type;
  uint32_t subject; // object id
  float x, y;
};

using EventList = std::vector<Event>;

} // namespace phago
