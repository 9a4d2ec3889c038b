// The rigid, paramecium-like cell (thesis 3.1.1, soft-body model, Figure 3.2): a heavy kernel
// inside two elliptical rings of satellites on springs, with cross connections between the
// rings so the kernel can never get out. One outer satellite is the front and is driven.
#pragma once
#include <Box2D/Box2D.h>

#include <cstdint>
#include <vector>

#include "body_tag.h"
#include "scene.h"

namespace phago {

class RigidCell : public Absorbable {
public:
  RigidCell(b2World& world, const RigidCellGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 centre, float length,
            float angle, uint32_t id);
  ~RigidCell();
  RigidCell(const RigidCell&) = delete;
  RigidCell& operator=(const RigidCell&) = delete;

  // Sets the front satellite's velocity toward the goal (which turns the cell); switches the
  // front to its counterpart when the goal is nearer that one.
  void drive(b2Vec2 goal, float speedFactor);
  // Far from the view it sleeps and its AI rests (level of detail); woken before it is seen.
  void setDormant(bool dormant);
  bool dormant = false;
  // Taken in when its pull timed out with its kernel inside but part of it still across its
  // owner's chain (absorption.cpp): it passes that chain and is drawn in until it is clear. Let go
  // there instead, a small cell's links lay between its kernel and its ring and, felt again,
  // pressed them together until the kernel left its ring (survival soak, ultra).
  bool crossing = false;
  // Scales every shape and joint length about the kernel (absorption and consumption shrink).
  void setScale(float scale);
  // Moves the whole cell toward `target` at `speed` as one piece (absorption pull), slowing to
  // distance * `rate` near it.
  void pull(b2Vec2 target, float speed, float rate);

  uint32_t id() const { return id_; }
  b2Body* kernel() const { return kernel_; }
  b2Vec2 position() const { return kernel_->GetPosition(); }
  const std::vector<b2Body*>& outer() const { return outer_; }
  const std::vector<b2Body*>& inner() const { return inner_; }
  int front() const { return front_; }
  float scale() const { return scale_; }
  float satelliteRadius() const { return spec_.satelliteRadius * scale_; }
  float kernelRadius() const { return kernelRadius_ * scale_; }
  float length() const { return length_; }
  // Thesis 3.3.1: the area of its initial ellipse, whatever it deforms to.
  float area() const { return area_; }
  int dynamicBodies() const { return int(outer_.size() + inner_.size()) + 1; }
  template <typename F>
  void forEachBody(F f) const {
    f(kernel_);
    for (b2Body* b : outer_) f(b);
    for (b2Body* b : inner_) f(b);
  }

private:
  const RigidCellGroupSpec& spec_;
  uint32_t id_;
  b2World& world_;
  b2Body* kernel_ = nullptr;
  std::vector<b2Body*> outer_, inner_;
  struct Joint {
    b2DistanceJoint* joint;
    float length;
  };
  std::vector<Joint> joints_;
  int front_ = 0;
  float scale_ = 1;
  float length_ = 0, area_ = 0, kernelRadius_ = 0;
};

} // namespace phago
