#include "rigid_cell.h"

#include <cmath>

#include "collision.h"
#include "deterministic_trig.h"

namespace phago {

RigidCell::RigidCell(b2World& world, const RigidCellGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 centre,
                     float length, float angle, uint32_t id)
    : spec_(spec), id_(id), world_(world), length_(length) {
  const float a = 0.5f * length - spec.satelliteRadius;
  const float b = 0.5f * length * spec.aspect - spec.satelliteRadius;
  area_ = b2_pi * (0.5f * length) * (0.5f * length * spec.aspect);
  const b2Rot rot(angle);

  b2BodyDef body;
  body.type = b2_dynamicBody;
  body.linearDamping = physics.linearDamping;
  body.angularDamping = physics.linearDamping;
  body.position = centre;
  b2CircleShape circle;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.friction = spec.friction;

  kernelRadius_ = spec.kernel * (spec.innerRing * b - spec.satelliteRadius);
  kernel_ = world.CreateBody(&body);
  circle.m_radius = kernelRadius_;
  fixture.density = spec.kernelDensity;
  fixture.filter.categoryBits = kKernel;
  fixture.filter.maskBits = kEverything;
  kernel_->CreateFixture(&fixture);
  tag(kernel_, Kind::RigidCell, id);

  body.fixedRotation = true;
  circle.m_radius = spec.satelliteRadius;
  fixture.density = spec.density;
  fixture.filter.categoryBits = kSatellite;
  // Satellites close enough that nothing slips between them, an even number so each has a counterpart.
  const float perimeter = b2_pi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  const int n = 2 * std::max(4, int(std::ceil(perimeter / spec.satelliteSpacing / 2)));
  for (int ring = 0; ring < 2; ++ring) {
    const float k = ring == 0 ? 1.0f : spec.innerRing;
    for (int i = 0; i < n; ++i) {
      const float t = 2 * b2_pi * i / n;
      body.position = centre + b2Mul(rot, b2Vec2(k * a * phago_cosf(t), k * b * phago_sinf(t)));
      b2Body* s = world.CreateBody(&body);
      s->CreateFixture(&fixture);
      tag(s, Kind::RigidCell, id);
      (ring == 0 ? outer_ : inner_).push_back(s);
    }
  }

  auto connect = [&](b2Body* x, b2Body* y, bool spring) {
    b2DistanceJointDef def;
    def.Initialize(x, y, x->GetPosition(), y->GetPosition());
    if (spring) {
      def.frequencyHz = spec.spring.frequencyHz;
      def.dampingRatio = spec.spring.dampingRatio;
    }
    joints_.push_back({static_cast<b2DistanceJoint*>(world.CreateJoint(&def)), def.length});
  };
  for (int i = 0; i < n; ++i) {
    const int next = (i + 1) % n, prev = (i + n - 1) % n;
    connect(outer_[i], outer_[next], false); // rings hold their perimeter
    connect(inner_[i], inner_[next], false);
    connect(inner_[i], outer_[i], true);     // the layers bound together
    connect(inner_[i], outer_[next], true);  // cross connections keep them in register
    connect(inner_[i], outer_[prev], true);
    connect(kernel_, inner_[i], true);
  }
}

RigidCell::~RigidCell() {
  forEachBody([&](b2Body* b) { world_.DestroyBody(b); });
}

void RigidCell::drive(b2Vec2 goal, float speedFactor) {
  const int n = int(outer_.size());
  const int opposite = (front_ + n / 2) % n;
  if ((outer_[opposite]->GetPosition() - goal).LengthSquared() < (outer_[front_]->GetPosition() - goal).LengthSquared())
    front_ = opposite;
  b2Vec2 heading = goal - outer_[front_]->GetPosition();
  if (heading.Normalize() < 1e-3f) return;
  outer_[front_]->SetLinearVelocity(spec_.speed * speedFactor * heading);
}

void RigidCell::setDormant(bool d) {
  dormant = d;
  forEachBody([&](b2Body* b) {
    if (d) b->SetLinearVelocity(b2Vec2_zero);
    b->SetAwake(!d);
  });
}

void RigidCell::setScale(float scale) {
  if (scale == scale_) return;
  const float ratio = scale / scale_;
  scale_ = scale;
  const b2Vec2 c = kernel_->GetPosition();
  forEachBody([&](b2Body* b) {
    b2CircleShape* shape = static_cast<b2CircleShape*>(b->GetFixtureList()->GetShape());
    shape->m_radius = (b == kernel_ ? kernelRadius_ : spec_.satelliteRadius) * scale;
    // It keeps its mass as it shrinks (what is digested goes to its digester when it is consumed).
    // Made lighter every step, its bodies were struck by the impulses Box2D warm-starts from the
    // step before: at scale 0.28 a step of digestion lightens them by a tenth, and their own
    // contacts shook them at up to 120 units/s until the kernel left its ring (survival soak, low).
    b->GetFixtureList()->SetDensity((b == kernel_ ? spec_.kernelDensity : spec_.density) / (scale * scale));
    b->ResetMassData();
    if (b != kernel_) b->SetTransform(c + ratio * (b->GetPosition() - c), 0);
  });
  for (Joint& j : joints_) j.joint->SetLength(j.length * scale);
}

void RigidCell::pull(b2Vec2 target, float speed, float rate) {
  b2Vec2 d = target - kernel_->GetPosition();
  const float distance = d.Normalize();
  const b2Vec2 v = std::fmin(speed, distance * rate) * d;
  forEachBody([&](b2Body* b) { b->SetLinearVelocity(v); });
}

} // namespace phago
