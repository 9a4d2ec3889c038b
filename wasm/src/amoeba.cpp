#include "amoeba.h"

#include <algorithm>
#include <cmath>

#include "collision.h"
#include "polygon.h"
#include "rng.h"

namespace phago {

namespace {

uint32_t mix(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

uint32_t particleId(const b2ParticleSystem& ps, int32 i) {
  return uint32_t(reinterpret_cast<uintptr_t>(ps.GetUserDataBuffer()[i]));
}

// Cytoplasm tints: mostly pale grey-beige hyaloplasm with darker refractive granules (thesis 4.1.1).
b2ParticleColor cytoplasmTint(Rng& rng) {
  const float u = rng.uniform();
  if (u < 0.14f) {
    const int v = int(rng.uniform(88, 128));
    return b2ParticleColor(uint8(v), uint8(v - 4), uint8(v - 12), 255);
  }
  const int v = int(rng.uniform(178, 222));
  const int warm = int(rng.uniform(0, 10));
  return b2ParticleColor(uint8(v), uint8(v - warm / 2), uint8(v - warm), 255);
}

} // namespace

float particleSizeFactor(uint32_t particleId) {
  const float u = float(mix(particleId) >> 8) * (1.0f / 16777216.0f);
  return 0.6f + 1.0f * u * u; // mostly small, a few large
}

Amoeba::Amoeba(b2World& world, const AmoebaSpec& spec, const PhysicsSpec& physics, uint32_t id, Rng& rng)
    : spec_(spec), id_(id), world_(world), timeStep_(physics.timeStep), linearDamping_(physics.linearDamping) {
  goal_ = b2Vec2(spec.x, spec.y);
  buildChain(world, physics);
  b2ParticleSystemDef def;
  def.radius = spec.cytoplasm.particleRadius;
  def.dampingStrength = spec.cytoplasm.damping;
  def.viscousStrength = spec.cytoplasm.viscosity;
  def.gravityScale = 0;
  particles_ = world.CreateParticleSystem(&def);
  fill(rng);
  updateOutline();
}

Amoeba::~Amoeba() {
  for (b2Body* b : links_) world_.DestroyBody(b);
  world_.DestroyParticleSystem(particles_);
}

void Amoeba::buildChain(b2World& world, const PhysicsSpec& physics) {
  const ChainSpec& c = spec_.chain;
  const int n = std::max(8, int(std::ceil(2 * b2_pi * spec_.radius / c.linkSpacing)));
  restLength_ = 2 * spec_.radius * std::sin(b2_pi / n);

  b2CircleShape circle;
  circle.m_radius = c.linkRadius;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = c.density;
  fixture.friction = 0.1f;
  fixture.filter.categoryBits = kChain;
  fixture.filter.maskBits = kEverything;

  b2BodyDef body;
  body.type = b2_dynamicBody;
  body.fixedRotation = true;
  body.linearDamping = physics.linearDamping;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * b2_pi * i / n;
    body.position.Set(spec_.x + spec_.radius * std::cos(a), spec_.y + spec_.radius * std::sin(a));
    b2Body* b = world.CreateBody(&body);
    b->CreateFixture(&fixture);
    links_.push_back(b);
  }
  for (int i = 0; i < n; ++i) {
    b2Body* a = links_[i];
    b2Body* b = links_[(i + 1) % n];
    b2DistanceJointDef link;
    link.Initialize(a, b, a->GetPosition(), b->GetPosition());
    link.length = restLength_;
    world.CreateJoint(&link);
    // Thesis 4.2.2: a distance joint alone stretches under load and opens gaps; a rope caps it.
    b2RopeJointDef cap;
    cap.bodyA = a;
    cap.bodyB = b;
    cap.localAnchorA.SetZero();
    cap.localAnchorB.SetZero();
    cap.maxLength = restLength_ * c.maxStretch;
    world.CreateJoint(&cap);
  }
  parts_.assign(n, Part::Wing);
}

void Amoeba::fill(Rng& rng) {
  const CytoplasmSpec& c = spec_.cytoplasm;
  const float inner = spec_.radius - spec_.chain.linkRadius - c.particleRadius;
  b2CircleShape shape;
  shape.m_radius = inner * std::sqrt(std::min(1.0f, c.fill));
  b2ParticleGroupDef group;
  group.flags = b2_waterParticle | b2_viscousParticle;
  group.shape = &shape;
  group.position.Set(spec_.x, spec_.y);
  particles_->CreateParticleGroup(group);

  const int32 count = particles_->GetParticleCount();
  b2ParticleColor* colors = particles_->GetColorBuffer();
  void** user = particles_->GetUserDataBuffer();
  for (int32 i = 0; i < count; ++i) {
    colors[i] = cytoplasmTint(rng);
    user[i] = reinterpret_cast<void*>(uintptr_t((id_ << 20) | uint32_t(i)));
  }
}

void Amoeba::partition(b2Vec2 goal) {
  const int n = int(links_.size());
  int nearest = 0;
  float best = b2_maxFloat;
  for (int i = 0; i < n; ++i) {
    const float d = (links_[i]->GetPosition() - goal).LengthSquared();
    if (d < best) best = d, nearest = i;
  }
  std::fill(parts_.begin(), parts_.end(), Part::Wing);
  const int frontHalf = std::max(0, int(std::lround(spec_.partition.front * n)) / 2);
  const int rearHalf = int(std::lround(spec_.partition.rear * n)) / 2;
  const int rear = (nearest + n / 2) % n;
  for (int k = -rearHalf; k <= rearHalf && spec_.partition.rear > 0; ++k) parts_[((rear + k) % n + n) % n] = Part::Rear;
  for (int k = -frontHalf; k <= frontHalf; ++k) parts_[((nearest + k) % n + n) % n] = Part::Front;
}

void Amoeba::drive(b2Vec2 goal, bool moving) {
  // LiquidFun particles have no linear damping; without it the cytoplasm coasts and carries
  // the cell on after the push ends. Same form as Box2D's body damping.
  const float keep = 1.0f / (1.0f + timeStep_ * linearDamping_);
  b2Vec2* v = particles_->GetVelocityBuffer();
  for (int32 i = 0, n = particles_->GetParticleCount(); i < n; ++i) v[i] *= keep;

  goal_ = goal;
  moving_ = false;
  if (!moving) return;
  b2Vec2 heading = goal - centroid_;
  const float distance = heading.Normalize();
  // A goal on the centroid has no direction; standing still is the only sensible answer.
  if (distance < 1e-3f) return;
  moving_ = true;
  partition(goal);
  const float speed = spec_.speed;
  for (size_t i = 0; i < links_.size(); ++i) {
    b2Body* b = links_[i];
    if (parts_[i] == Part::Front) {
      b->SetLinearVelocity(speed * heading);
    } else if (parts_[i] == Part::Rear) {
      b2Vec2 in = centroid_ - b->GetPosition();
      if (in.Normalize() > 1e-3f) b->SetLinearVelocity(speed * in);
    }
  }
}

void Amoeba::updateOutline() {
  outline_.resize(links_.size());
  for (size_t i = 0; i < links_.size(); ++i) outline_[i] = links_[i]->GetPosition();
  centroid_ = polygonCentroid(outline_.data(), outline_.size());
}

void Amoeba::measure(EventList& events) {
  updateOutline();
  const size_t n = outline_.size();
  maxStretch_ = 0;
  for (size_t i = 0; i < n; ++i) {
    const float len = (outline_[(i + 1) % n] - outline_[i]).Length();
    maxStretch_ = std::max(maxStretch_, len / restLength_);
  }

  const int32 count = particles_->GetParticleCount();
  const b2Vec2* pos = particles_->GetPositionBuffer();
  std::vector<uint32_t> now;
  for (int32 i = 0; i < count; ++i) {
    if (pointInPolygon(outline_.data(), n, pos[i])) continue;
    const uint32_t pid = particleId(*particles_, i);
    now.push_back(pid);
    if (!std::binary_search(outsideIds_.begin(), outsideIds_.end(), pid))
      events.push_back({EventType::ParticleLeaked, id_, pos[i].x, pos[i].y});
  }
  std::sort(now.begin(), now.end());
  outsideIds_.swap(now);
}

float Amoeba::area() const {
  const float r = particles_->GetRadius();
  return float(particles_->GetParticleCount()) * b2_pi * r * r;
}

} // namespace phago
