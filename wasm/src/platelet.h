// A platelet (thesis 3.1.4): one ring of satellites on springs around a heavy kernel, an
// interlayer disc that stiffens the ring without touching the kernel, and a static anchor that
// caps (rope joint) and pulls back (spring force) the kernel, so a pushed platelet returns.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "scene.h"

namespace phago {

class Rng;

class Platelet {
public:
  Platelet(b2World& world, const PlateletGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 centre, float radius,
           uint32_t id, Rng& rng);
  ~Platelet();
  Platelet(const Platelet&) = delete;
  Platelet& operator=(const Platelet&) = delete;

  // Before the physics step: the anchor's pull toward its rest point.
  void pull();

  uint32_t id() const { return id_; }
  const std::vector<b2Body*>& satellites() const { return satellites_; }
  b2Body* kernel() const { return kernel_; }
  b2Vec2 anchor() const { return anchorPoint_; }
  float kernelRadius() const { return spec_.kernelRadius; }
  float satelliteRadius() const { return spec_.satelliteRadius; }
  float restRadius() const { return restRadius_; }
  int dynamicBodies() const { return int(satellites_.size()) + 2; }

private:
  const PlateletGroupSpec& spec_;
  uint32_t id_;
  b2World& world_;
  b2Body* kernel_ = nullptr;
  b2Body* interlayer_ = nullptr;
  b2Body* anchor_ = nullptr;
  std::vector<b2Body*> satellites_;
  b2Vec2 anchorPoint_;
  float restRadius_ = 0;
  float mass_ = 0; // the whole platelet's, so every size returns alike
};

} // namespace phago
