// A quality level: how much accuracy a world buys with how much time (issue: speed versus
// accuracy). The named levels live as data in public/quality.json; the core receives one level
// as JSON and re-parameterises a running world in place.
#pragma once
#include <cstdint>
#include <string>

namespace phago {

struct QualitySpec {
  std::string name = "scene";
  int substeps = 1;            // physics steps per scene time step
  int velocityIterations = 0;  // 0: the scene's own
  int positionIterations = 0;
  int particleIterations = 0;
  float particleScale = 1;     // particle radius relative to the scene's (so particles per area)
  float linkScale = 1;         // chain link spacing relative to the scene's (so links per length)
  float detailDistance = 1e9f; // beyond the view by this much, platelets become discs, rigid cells sleep
  float detailHysteresis = 1.25f; // simplified beyond this times detailDistance, restored within detailDistance
  bool plateletRings = true;   // near the view: ring soft bodies (true) or single discs
};

struct QualityResult {
  bool ok = false;
  std::string error; // "quality: <field>: <reason>"
  QualitySpec quality;
};

QualityResult parseQuality(const char* json, uint32_t length);

} // namespace phago
