#include "agar.h"

#include "collision.h"

namespace phago {

Agar::Agar(b2World& world, const AgarGroupSpec& spec, const PhysicsSpec& physics, b2Vec2 at, float radius, uint32_t id)
    : radius(radius), id_(id) {
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = at;
  def.linearDamping = physics.linearDamping;
  def.angularDamping = physics.linearDamping;
  body_ = world.CreateBody(&def);
  b2CircleShape circle;
  circle.m_radius = radius;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = spec.density;
  fixture.friction = spec.friction;
  fixture.filter.categoryBits = kAgar;
  body_->CreateFixture(&fixture);
  tag(body_, Kind::Agar, id);
}

Agar::~Agar() { body_->GetWorld()->DestroyBody(body_); }

void Agar::setScale(float s) {
  // The mass stays as it was: a pellet digested to a fifth of its radius would weigh a
  // twenty-fifth, and one that light, squeezed by the cytoplasm against the chain, was flung
  // about at 100 units/s and tore links past their rope caps.
  b2Fixture* f = body_->GetFixtureList();
  f->SetDensity(f->GetDensity() * (scale_ * scale_) / (s * s));
  scale_ = s;
  static_cast<b2CircleShape*>(f->GetShape())->m_radius = radius * s;
  body_->ResetMassData();
}

} // namespace phago
