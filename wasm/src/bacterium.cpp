#include "bacterium.h"

#include <algorithm>

#include "collision.h"

namespace phago {

namespace {

// Centres of the rod's circles along its axis, from tail to head.
float segmentOffset(const BacteriaGroupSpec& s, int i) {
  if (s.segments == 1) return 0;
  const float span = s.length - s.width;
  return -0.5f * span + span * float(i) / float(s.segments - 1);
}

} // namespace

Bacterium::Bacterium(b2World& world, const BacteriaGroupSpec& spec, int group, const PhysicsSpec& physics, b2Vec2 at,
                     float angle, uint32_t id, uint64_t seed)
    : spec_(spec), group_(group), id_(id), rng_(seed), damping_(physics.linearDamping) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = at;
  def.angle = angle;
  def.linearDamping = physics.linearDamping;
  def.angularDamping = physics.linearDamping;
  body_ = world.CreateBody(&def);
  for (int i = 0; i < spec.segments; ++i) {
    b2CircleShape circle;
    circle.m_radius = 0.5f * spec.width;
    circle.m_p.Set(segmentOffset(spec, i), 0);
    b2FixtureDef fixture;
    fixture.shape = &circle;
    fixture.density = spec.density;
    fixture.friction = spec.friction;
    fixture.filter.categoryBits = kBacterium;
    body_->CreateFixture(&fixture);
  }
  tag(body_, Kind::Bacterium, id);
  restartDivision();
}

Bacterium::~Bacterium() { body_->GetWorld()->DestroyBody(body_); }

float Bacterium::area() const {
  const float r = 0.5f * spec_.width;
  return (spec_.length - spec_.width) * spec_.width + b2_pi * r * r;
}

void Bacterium::setScale(float s) {
  for (b2Fixture* f = body_->GetFixtureList(); f; f = f->GetNext()) {
    f->SetDensity(f->GetDensity() * (scale_ * scale_) / (s * s));
    auto* circle = static_cast<b2CircleShape*>(f->GetShape());
    circle->m_radius = 0.5f * spec_.width * s;
    circle->m_p *= s / scale_;
  }
  scale_ = s;
  body_->ResetMassData();
}

void Bacterium::restartDivision() { divisionLeft_ = rng_.uniform(spec_.division.min, spec_.division.max); }

bool Bacterium::dueToDivide(float dt) {
  divisionLeft_ -= dt;
  return divisionLeft_ <= 0;
}

void Bacterium::swim(float dt, const ChemicalField* field) {
  // Being drawn through a gate, it is moved by the absorption alone.
  if (stage == Stage::Absorbing) return;
  const bool free = stage == Stage::Free;
  if (tumbleLeft_ > 0) {
    tumbleLeft_ -= dt;
    body_->SetAngularVelocity(tumbleLeft_ > 0 ? turnRate_ : 0);
    return;
  }
  float rate = 1 / spec_.runTime;
  if (free && field && spec_.senses >= 0) {
    const b2Vec2 head = position() + reach() * axis();
    const float c = field->concentration(head, spec_.senses);
    if (remembered_ >= 0 && c > remembered_) rate *= 1 - spec_.chemotaxis;
    remembered_ = remembered_ < 0 ? c : remembered_ + (c - remembered_) * std::min(1.0f, dt / spec_.memory);
  }
  if (rng_.uniform() < rate * dt) {
    const float turn = rng_.uniform(-1, 1) * spec_.tumbleAngle * (b2_pi / 180);
    tumbleLeft_ = spec_.tumbleTime;
    turnRate_ = turn / spec_.tumbleTime;
    body_->SetAngularVelocity(turnRate_);
    return;
  }
  // Thrust that the fluid's drag balances at the swimming speed: low Reynolds number, as everything here.
  const float speed = spec_.speed * (free ? 1 : spec_.wriggle);
  body_->ApplyForceToCenter(body_->GetMass() * damping_ * speed * axis(), true);
}

} // namespace phago
