#include "platelet.h"

#include <cmath>

#include "body_tag.h"
#include "collision.h"
#include "deterministic_trig.h"
#include "rng.h"

namespace phago {

namespace {

b2Vec2 rotate(b2Vec2 v, float angle) { return b2Mul(b2Rot(angle), v); }

void setOnlyFixture(b2Body* body, const b2FixtureDef& def) {
  while (b2Fixture* f = body->GetFixtureList()) body->DestroyFixture(f);
  body->CreateFixture(&def);
}

} // namespace

Platelet::Platelet(b2World& world, const PlateletGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 centre,
                   float radius, uint32_t id, Rng& rng)
    : spec_(spec), id_(id), world_(world), linearDamping_(physics.linearDamping), anchorPoint_(centre) {
  restRadius_ = radius - spec.satelliteRadius;
  // Slightly distorted, not perfect circles (thesis 4.1.1): a seeded ellipse per platelet.
  const float squash = rng.uniform(0.0f, 0.07f);
  const float tilt = rng.uniform(0.0f, b2_pi);
  for (int i = 0; i < spec.satellites; ++i) {
    const float a = 2 * b2_pi * i / spec.satellites;
    const float r = restRadius_ * (1 + squash * phago_cosf(2 * (a - tilt)));
    rest_.emplace_back(r * phago_cosf(a), r * phago_sinf(a));
  }

  b2BodyDef body;
  body.type = b2_dynamicBody;
  body.linearDamping = linearDamping_;
  body.angularDamping = linearDamping_;
  body.position = centre;
  kernel_ = world.CreateBody(&body);
  tag(kernel_, Kind::Platelet, id);
  buildRing();

  mass_ = kernel_->GetMass() + interlayer_->GetMass();
  for (b2Body* s : satellites_) mass_ += s->GetMass();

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
}

Platelet::~Platelet() {
  dropRing();
  world_.DestroyBody(kernel_);
  world_.DestroyBody(anchor_);
}

void Platelet::buildRing() {
  const b2Vec2 centre = kernel_->GetPosition();
  const b2Vec2 velocity = kernel_->GetLinearVelocity();
  const float turn = model_ == Model::Disc ? kernel_->GetAngle() + discTurn_ : 0.0f;

  b2CircleShape circle;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.friction = spec_.friction;
  circle.m_radius = spec_.kernelRadius;
  fixture.density = spec_.kernelDensity;
  fixture.filter.categoryBits = kKernel;
  fixture.filter.maskBits = uint16_t(kEverything & ~kInterlayer);
  setOnlyFixture(kernel_, fixture);

  b2BodyDef body;
  body.type = b2_dynamicBody;
  body.linearDamping = linearDamping_;
  body.angularDamping = linearDamping_;
  body.position = centre;
  body.linearVelocity = velocity;
  interlayer_ = world_.CreateBody(&body);
  circle.m_radius = std::max(spec_.kernelRadius, spec_.interlayer * restRadius_);
  fixture.density = spec_.density;
  fixture.filter.categoryBits = kInterlayer;
  fixture.filter.maskBits = kSatellite;
  interlayer_->CreateFixture(&fixture);
  tag(interlayer_, Kind::Platelet, id_);

  circle.m_radius = spec_.satelliteRadius;
  fixture.filter.categoryBits = kSatellite;
  fixture.filter.maskBits = kEverything;
  body.fixedRotation = true;
  body.angularDamping = 0;
  for (const b2Vec2& offset : rest_) {
    body.position = centre + rotate(offset, turn);
    b2Body* s = world_.CreateBody(&body);
    s->CreateFixture(&fixture);
    tag(s, Kind::Platelet, id_);
    satellites_.push_back(s);
  }
  const size_t n = satellites_.size();
  for (size_t i = 0; i < n; ++i) {
    b2Body* s = satellites_[i];
    b2DistanceJointDef spoke;
    spoke.Initialize(kernel_, s, kernel_->GetPosition(), s->GetPosition());
    spoke.frequencyHz = spec_.spring.frequencyHz;
    spoke.dampingRatio = spec_.spring.dampingRatio;
    world_.CreateJoint(&spoke);
    b2Body* next = satellites_[(i + 1) % n];
    b2DistanceJointDef rim;
    rim.Initialize(s, next, s->GetPosition(), next->GetPosition());
    world_.CreateJoint(&rim);
    // A soft link to the satellite after next resists bending, so a hard push cannot fold the
    // ring (neighbours swapping order) and crease the texture.
    b2Body* skip = satellites_[(i + 2) % n];
    b2DistanceJointDef bend;
    bend.Initialize(s, skip, s->GetPosition(), skip->GetPosition());
    bend.frequencyHz = spec_.spring.frequencyHz;
    bend.dampingRatio = spec_.spring.dampingRatio;
    world_.CreateJoint(&bend);
  }
}

void Platelet::dropRing() {
  for (b2Body* s : satellites_) world_.DestroyBody(s);
  satellites_.clear();
  if (interlayer_) world_.DestroyBody(interlayer_);
  interlayer_ = nullptr;
}

float Platelet::orientation() const {
  const b2Vec2 now = satellites_[0]->GetPosition() - kernel_->GetPosition();
  return phago_atan2f(now.y, now.x) - phago_atan2f(rest_[0].y, rest_[0].x);
}

void Platelet::setModel(Model model) {
  if (model == model_) return;
  if (model == Model::Disc) {
    discTurn_ = orientation() - kernel_->GetAngle();
    dropRing();
    b2CircleShape circle;
    circle.m_radius = radius();
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.friction = spec_.friction;
    fixture.density = mass_ / (b2_pi * circle.m_radius * circle.m_radius); // same mass as the ring
    fixture.filter.categoryBits = kSatellite;
    fixture.filter.maskBits = kEverything;
    setOnlyFixture(kernel_, fixture);
  } else {
    buildRing();
  }
  model_ = model;
}

bool Platelet::discWouldTouchACell() const {
  // The disc is built about the kernel at the rest shape: a cell's body within its radius would be
  // overlapped at once, whether the ring touches it now or, dented, has just let go of it.
  struct Query : b2QueryCallback {
    b2Vec2 centre;
    float radius;
    bool found = false;
    bool ReportFixture(b2Fixture* f) override {
      const Kind k = kindOf(f->GetBody());
      if (k != Kind::Chain && k != Kind::RigidCell) return true;
      const float reach = radius + f->GetShape()->m_radius + b2_linearSlop;
      found = (f->GetBody()->GetPosition() - centre).LengthSquared() < reach * reach;
      return !found;
    }
  } query;
  query.centre = kernel_->GetPosition();
  query.radius = radius();
  b2AABB box; // a fixture's box holds its circle, so one within reach overlaps this one
  const b2Vec2 half(radius() + b2_linearSlop, radius() + b2_linearSlop);
  box.lowerBound = query.centre - half;
  box.upperBound = query.centre + half;
  world_.QueryAABB(&query, box);
  return query.found;
}

b2Vec2 Platelet::vertex(int i) const {
  if (model_ == Model::Ring) return satellites_[size_t(i)]->GetPosition();
  return kernel_->GetPosition() + rotate(rest_[size_t(i)], kernel_->GetAngle() + discTurn_);
}

void Platelet::pull() {
  // Not waking it: a resting platelet is already home, and sleeping ones cost nothing.
  const b2Vec2 offset = anchorPoint_ - kernel_->GetPosition();
  if (offset.LengthSquared() < 1e-6f) return;
  kernel_->ApplyForceToCenter(spec_.anchor.pull * mass_ * offset, false);
}

} // namespace phago
