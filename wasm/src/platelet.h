// A platelet (thesis 3.1.4): one ring of satellites on springs around a heavy kernel, an
// interlayer disc that stiffens the ring without touching the kernel, and a static anchor that
// caps (rope joint) and pulls back (spring force) the kernel, so a pushed platelet returns.
// Far from the camera it is simplified to one disc body (thesis 4.2.1) and restored, at its
// current place and rest shape, before it comes into view.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "scene.h"

namespace phago {

class Rng;

class Platelet {
public:
  enum class Model { Ring, Disc };

  Platelet(b2World& world, const PlateletGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 centre, float radius,
           uint32_t id, Rng& rng);
  ~Platelet();
  Platelet(const Platelet&) = delete;
  Platelet& operator=(const Platelet&) = delete;

  // Before the physics step: the anchor's pull toward its rest point.
  void pull();
  void setModel(Model model);
  // The disc, built at the rest shape, would overlap a cell's body (an amoeba's chain link or a
  // rigid cell's): the ring is dented there, or was until a moment ago, and the disc would push
  // that cell's links past their caps at once.
  bool discWouldTouchACell() const;

  Model model() const { return model_; }
  uint32_t id() const { return id_; }
  b2Body* kernel() const { return kernel_; }
  // Outer satellites (empty while a disc).
  const std::vector<b2Body*>& satellites() const { return satellites_; }
  // Outline points, one per satellite, whichever the model: a disc shows its rest shape.
  int vertexCount() const { return int(rest_.size()); }
  b2Vec2 vertex(int i) const;
  b2Vec2 anchor() const { return anchorPoint_; }
  float kernelRadius() const { return spec_.kernelRadius; }
  float satelliteRadius() const { return spec_.satelliteRadius; }
  float restRadius() const { return restRadius_; }
  float radius() const { return restRadius_ + spec_.satelliteRadius; }
  int dynamicBodies() const { return model_ == Model::Ring ? int(satellites_.size()) + 2 : 1; }

private:
  void buildRing();
  void dropRing();
  float orientation() const; // of satellite 0 about the kernel, relative to its rest angle

  const PlateletGroupSpec& spec_;
  uint32_t id_;
  b2World& world_;
  float linearDamping_;
  b2Body* kernel_ = nullptr;
  b2Body* interlayer_ = nullptr;
  b2Body* anchor_ = nullptr;
  std::vector<b2Body*> satellites_;
  std::vector<b2Vec2> rest_; // satellite offsets from the kernel at orientation 0
  b2Vec2 anchorPoint_;
  float restRadius_ = 0;
  float mass_ = 0;          // of the whole ring model; the disc gets the same
  float discTurn_ = 0;      // disc model: orientation minus the kernel's angle
  Model model_ = Model::Ring;
};

} // namespace phago
