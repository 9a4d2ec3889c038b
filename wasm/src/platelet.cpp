#include "platelet.h"

#include <cmath>

#include "body_tag.h"
#include "collision.h"
#include "rng.h"

namespace phago {

Platelet::Platelet(b2World& world, const PlateletGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 centre,
                   float radius, uint32_t id, Rng& rng)
    : spec_(spec), id_(id), world_(world), anchorPoint_(centre) {
  restRadius_ = radius - spec.satelliteRadius;

  b2BodyDef body;
  body.type = b2_dynamicBody;
  body.linearDamping = physics.linearDamping;
  body.angularDamping = physics.linearDamping;
  body.position = centre;

  b2CircleShape circle;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.friction = 0.2f;

  kernel_ = world.CreateBody(&body);
  circle.m_radius = spec.kernelRadius;
  fixture.density = spec.kernelDensity;
  fixture.filter.categoryBits = kKernel;
  fixture.filter.maskBits = uint16_t(kEverything & ~kInterlayer);
  kernel_->CreateFixture(&fixture);
  tag(kernel_, Kind::Platelet, id);

  interlayer_ = world.CreateBody(&body);
  circle.m_radius = std::max(spec.kernelRadius, spec.interlayer * restRadius_);
  fixture.density = spec.density;
  fixture.filter.categoryBits = kInterlayer;
  fixture.filter.maskBits = kSatellite;
  interlayer_->CreateFixture(&fixture);
  tag(interlayer_, Kind::Platelet, id);

  // Slightly distorted, not perfect circles (thesis 4.1.1): a seeded ellipse per platelet.
  const float squash = rng.uniform(0.0f, 0.07f);
  const float tilt = rng.uniform(0.0f, b2_pi);
  const int n = spec.satellites;
  circle.m_radius = spec.satelliteRadius;
  fixture.density = spec.density;
  fixture.filter.categoryBits = kSatellite;
  fixture.filter.maskBits = kEverything;
  body.fixedRotation = true;
  body.angularDamping = 0;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * b2_pi * i / n;
    const float r = restRadius_ * (1 + squash * std::cos(2 * (a - tilt)));
    body.position = centre + b2Vec2(r * std::cos(a), r * std::sin(a));
    b2Body* s = world.CreateBody(&body);
    s->CreateFixture(&fixture);
    tag(s, Kind::Platelet, id);
    satellites_.push_back(s);
  }
  for (int i = 0; i < n; ++i) {
    b2Body* s = satellites_[i];
    b2DistanceJointDef spoke;
    spoke.Initialize(kernel_, s, kernel_->GetPosition(), s->GetPosition());
    spoke.frequencyHz = spec.spring.frequencyHz;
    spoke.dampingRatio = spec.spring.dampingRatio;
    world.CreateJoint(&spoke);
    b2Body* next = satellites_[(i + 1) % n];
    b2DistanceJointDef rim;
    rim.Initialize(s, next, s->GetPosition(), next->GetPosition());
    world.CreateJoint(&rim);
  }

  b2BodyDef fixed;
  fixed.position = centre;
  anchor_ = world.CreateBody(&fixed); // no fixture: it never collides
  b2RopeJointDef rope;
  rope.bodyA = anchor_;
  rope.bodyB = kernel_;
  rope.localAnchorA.SetZero();
  rope.localAnchorB.SetZero();
  rope.maxLength = spec.anchor.maxDistance;
  world.CreateJoint(&rope);

  mass_ = kernel_->GetMass() + interlayer_->GetMass();
  for (b2Body* s : satellites_) mass_ += s->GetMass();
}

Platelet::~Platelet() {
  for (b2Body* s : satellites_) world_.DestroyBody(s);
  world_.DestroyBody(interlayer_);
  world_.DestroyBody(kernel_);
  world_.DestroyBody(anchor_);
}

void Platelet::pull() {
  // Not waking it: a resting platelet is already home, and sleeping ones cost nothing.
  const b2Vec2 offset = anchorPoint_ - kernel_->GetPosition();
  if (offset.LengthSquared() < 1e-6f) return;
  kernel_->ApplyForceToCenter(spec_.anchor.pull * mass_ * offset, false);
}

} // namespace phago
