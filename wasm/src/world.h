// A world: one Box2D world and the objects a scene lists, stepped at a fixed time step.
// Only the subsystems a scene needs are built (no particle system without an amoeba).
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "absorption.h"
#include "chemical_field.h"
#include "dish.h"
#include "division.h"
#include "events.h"
#include "population.h"
#include "quality.h"
#include "scene.h"
#include "state_buffer.h"

namespace phago {

class World {
public:
  // Returns null and sets `error` when the scene cannot be built (e.g. objects do not fit).
  static std::unique_ptr<World> create(const SceneSpec& scene, uint32_t seed, std::string& error);
  ~World();

  void setInput(b2Vec2 goal, uint32_t buttons);
  // Re-parameterises the running world; false (and `error`) if the level does not suit the scene.
  bool setQuality(const QualitySpec& quality, std::string& error);
  // The camera's view rectangle, for level of detail. Until set, everything counts as in view.
  void setView(b2Vec2 centre, b2Vec2 halfExtent);
  // Advances `steps` fixed steps, then rewrites the state buffer.
  void step(int steps);
  const std::vector<uint32_t>& state() const { return state_.words(); }

  uint32_t frame() const { return frame_; }
  double time() const { return time_; }
  float timeStep() const { return scene_.physics.timeStep / float(quality_.substeps); }
  const QualitySpec& quality() const { return quality_; }
  int fullDetailPlatelets() const;
  const SceneSpec& scene() const { return scene_; }
  const Dish& dish() const { return dish_; }
  b2World& box2d() { return world_; }
  const Population& population() const { return pop_; }
  const std::vector<std::unique_ptr<Amoeba>>& amoebas() const { return pop_.amoebas; }
  const std::vector<std::unique_ptr<Platelet>>& platelets() const { return pop_.platelets; }
  const std::vector<std::unique_ptr<Agar>>& agar() const { return pop_.agar; }
  const std::vector<std::unique_ptr<RigidCell>>& rigidCells() const { return pop_.rigidCells; }
  const std::vector<std::unique_ptr<Bacterium>>& bacteria() const { return pop_.bacteria; }
  const Absorption& absorption() const { return absorption_; }
  // The chemical field, or null when the scene has no "chemistry".
  ChemicalField* chemistry() { return chemistry_.get(); }
  const ChemicalField* chemistry() const { return chemistry_.get(); }
  const Division& division() const { return division_; }
  Amoeba* player() const { return player_; }
  int dynamicBodies() const;
  uint32_t particlesOutside() const;
  int32_t particleCount() const;
  const EventList& events() const { return events_; }

private:
  explicit World(const SceneSpec& scene);
  bool populate(uint32_t seed, std::string& error);
  void stepOnce();
  // The area of the objects amoeba `cell` holds inside: its area target makes room for them.
  float inclusions(uint32_t cell) const;
  // Issue 17: where a rival crawls: to a cell it could engulf in sight, else up its attractant's
  // gradient, else to the nearest food in sight, else where its wanderer goes.
  b2Vec2 rivalGoal(const Amoeba& rival, float dt);
  // Where a paramecium swims: away from the nearest cell that could absorb it and comes close.
  b2Vec2 rigidGoal(const RigidCell& cell, float dt);
  void updateDetail();
  void stepBacteria(float dt);
  bool divide(Bacterium& mother);
  void writeState();

  SceneSpec scene_; // owned: objects keep references into it
  b2World world_;
  ParticleIds particleIds_; // shared by the amoebas
  Dish dish_{};
  Population pop_;
  Absorption absorption_;
  std::unique_ptr<ChemicalField> chemistry_;
  Division division_;
  Amoeba* player_ = nullptr; // the player's first cell (divisions add more, fusions keep this one)
  b2Vec2 goal_{0, 0};
  uint32_t buttons_ = 0;
  bool splitHeld_ = false; // the split bit at the last step: a split starts when it turns on
  uint32_t frame_ = 0;
  double time_ = 0;
  QualitySpec quality_;
  b2Vec2 viewCentre_{0, 0}, viewHalf_{1e9f, 1e9f};
  uint32_t nextId_ = 1;
  uint32_t seed_ = 0;
  EventList events_;
  StateBuffer state_;
};

} // namespace phago
