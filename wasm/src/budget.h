// What a scene will build, estimated before anything is built, and the budget a world must stay
// within (docs/scenes.md, "Budget"). The estimate covers memory (bodies, fixtures, joints,
// particles, broadphase proxies, first-step contacts, bytes) and the work of one step, so an
// accepted scene always builds and takes its first step in bounded time and memory.
#pragma once
#include <cstdint>
#include <string>

#include "quality.h"
#include "scene.h"

namespace phago {

struct Estimate {
  double bodies = 0, fixtures = 0, joints = 0, particles = 0;
  double contacts = 0; // broadphase pairs of the first step
  double touching = 0; // of which circles really overlap (solved every step: the costly ones)
  double bytes = 0;    // Box2D/LiquidFun heap, measured per item (phago_bench budget)
  double work = 0;     // estimated time of one step in nanoseconds (native g++ -O3, measured per item)
  Estimate& operator+=(const Estimate& o);
};

// The budget of one world, and of all worlds alive in one module together.
struct BudgetDef {
  double maxBytes = 256.0 * (1 << 20);
  double maxWork = 1.5e9;             // ns: the first step of the worst accepted scene (docs/scenes.md)
  double maxCellParticles = 60000;    // per amoeba (LiquidFun's buffers grow by doubling)
  double maxModuleBytes = 1024.0 * (1 << 20); // the wasm heap stops at 2 GiB
};
inline constexpr BudgetDef kBudget{};

struct BudgetCheck {
  bool ok = true;
  std::string error; // names the biggest contributor
  Estimate total;
};

// The scene at a quality level (particle and link scales; platelets counted at full detail,
// since level of detail may restore any of them at any step).
BudgetCheck checkBudget(const SceneSpec& scene, const QualitySpec& quality);

} // namespace phago
