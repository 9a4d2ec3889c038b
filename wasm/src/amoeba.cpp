#include "amoeba.h"

#include <algorithm>
#include <cmath>

#include "body_tag.h"
#include "collision.h"
#include "deterministic_trig.h"
#include "polygon.h"
#include "room_climb.h"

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

// Cytoplasm added by growth is drawn in another tint, so the player sees how much it grew (B.2).
b2ParticleColor grownTint(Rng& rng) {
  const int v = int(rng.uniform(176, 206));
  return b2ParticleColor(uint8(v - 14), uint8(v + 6), uint8(v - 34), 255);
}

} // namespace

float particleSizeFactor(uint32_t particleId) {
  const float u = float(mix(particleId) >> 8) * (1.0f / 16777216.0f);
  return 0.6f + 1.0f * u * u; // mostly small, a few large
}

Amoeba::Amoeba(b2World& world, const AmoebaSpec& spec, const PhysicsSpec& physics, uint32_t id, Rng& rng,
               ParticleIds& particleIds)
    : spec_(spec), id_(id), world_(world), rng_(rng.next64()), timeStep_(physics.timeStep),
      linearDamping_(physics.linearDamping), particleIds_(particleIds) {
  goal_ = b2Vec2(spec.x, spec.y);
  buildChain();
  particles_ = createParticles(spec.cytoplasm.particleRadius);
  fill(rng);
  initialLinks_ = int(links_.size());
  initialRestLength_ = restLength_;
  initialParticles_ = particles_->GetParticleCount();
  cytoplasm_ = initialParticles_;
  if (spec.area.hold) area_ = std::make_unique<CellArea>(world, links_, initialParticles_);
  updateOutline();
}

Amoeba::~Amoeba() {
  area_.reset(); // the joint goes before the bodies it names
  for (b2Body* b : links_) world_.DestroyBody(b);
  world_.DestroyParticleSystem(particles_);
}

void Amoeba::buildChain() {
  const float reserve = spec_.chain.reserve;
  const int n = std::max(8, int(std::ceil(2 * b2_pi * spec_.radius * reserve / spec_.chain.linkSpacing)));
  restLength_ = 2 * spec_.radius * phago_sinf(b2_pi / n) * reserve;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * b2_pi * i / n;
    links_.push_back(createLink(b2Vec2(spec_.x + spec_.radius * phago_cosf(a), spec_.y + spec_.radius * phago_sinf(a))));
  }
  for (int i = 0; i < n; ++i) joinLinks(links_[i], links_[(i + 1) % n]);
  parts_.assign(n, Part::Wing);
}

b2Body* Amoeba::createLink(b2Vec2 at) {
  b2BodyDef body;
  body.type = b2_dynamicBody;
  body.fixedRotation = true;
  body.linearDamping = linearDamping_;
  body.position = at;
  b2CircleShape circle;
  circle.m_radius = linkRadius();
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = spec_.chain.density;
  fixture.friction = spec_.chain.friction;
  fixture.filter.categoryBits = kChain;
  fixture.filter.maskBits = kEverything;
  fixture.userData = reinterpret_cast<void*>(uintptr_t(nextLinkSerial_++));
  b2Body* b = world_.CreateBody(&body);
  b->CreateFixture(&fixture);
  tag(b, Kind::Chain, id_);
  return b;
}

uint32_t Amoeba::linkSerial(const b2Body* link) {
  return uint32_t(reinterpret_cast<uintptr_t>(link->GetFixtureList()->GetUserData()));
}

void Amoeba::joinLinks(b2Body* a, b2Body* b) {
  // The cortex (scene.h ChainSpec): a spring toward the circle's spacing, not a rigid rod at the
  // membrane's rest length, which with the area held would pin the outline to one perimeter.
  b2DistanceJointDef link;
  link.Initialize(a, b, a->GetPosition(), b->GetPosition());
  link.length = cortexLength();
  link.frequencyHz = spec_.chain.tensionHz;
  link.dampingRatio = spec_.chain.tensionDamping;
  world_.CreateJoint(&link);
  // Thesis 4.2.2: a spring alone stretches under load and opens gaps; a rope caps it. The rope is
  // the membrane itself, unfolded: at its rest length. Past that the solver only lets a pile
  // press it by its slop (ChainSpec::maxStretch), not by the cortex's own give as well.
  b2RopeJointDef cap;
  cap.bodyA = a;
  cap.bodyB = b;
  cap.localAnchorA.SetZero();
  cap.localAnchorB.SetZero();
  cap.maxLength = restLength_;
  world_.CreateJoint(&cap);
}

const ParticleTag& Amoeba::particleTag(int32_t i) const {
  return tags_[reinterpret_cast<uintptr_t>(particles_->GetUserDataBuffer()[i])];
}

void* Amoeba::newTag(uint32_t generation) { return adoptTag({particleIds_.next++, generation}); }

void* Amoeba::adoptTag(const ParticleTag& tag) {
  uintptr_t slot = tags_.size();
  if (freeTags_.empty()) {
    tags_.push_back(tag);
  } else {
    slot = freeTags_.back();
    freeTags_.pop_back();
    tags_[slot] = tag;
  }
  return reinterpret_cast<void*>(slot);
}

void Amoeba::grow(float area) {
  ++meals_;
  const float r = particles_->GetRadius();
  pendingParticles_ += int(std::lround(area / (b2_pi * r * r)));
}

float Amoeba::roomAt(b2Vec2 p) const {
  float least = b2_maxFloat;
  const size_t n = outline_.size();
  for (size_t k = 0; k < n; ++k) {
    const b2Vec2 u = outline_[k], e = outline_[(k + 1) % n] - u;
    const float t = std::fmax(0.0f, std::fmin(1.0f, b2Dot(p - u, e) / std::fmax(1e-9f, e.LengthSquared())));
    least = std::fmin(least, (p - (u + t * e)).LengthSquared());
  }
  return (pointInPolygon(outline_.data(), n, p) ? 1.0f : -1.0f) * std::sqrt(least) - linkRadius();
}

b2Vec2 Amoeba::spawnPoint() const {
  // The centroid, as in the thesis, if a batch (a particle's radius about it) fits there clear of
  // the chain; else up the room (roomAt) from it, a link's radius a step, until it fits. Tested
  // only for lying inside the outline, a centroid in a deep fold 0.37 from the chain got a batch
  // across the chain and a particle outside it (30-minute survival soak, low).
  const float need = (1 + std::sqrt(2.0f)) * particles_->GetRadius();
  return climbToRoom(centroid_, need, linkRadius(), [this](b2Vec2 p) { return roomAt(p); });
}

void Amoeba::applyGrowth() {
  if (pendingParticles_ <= 0) return;
  const int batch = std::min(pendingParticles_, spec_.cytoplasm.growthPerStep);
  const b2Vec2 at = spawnPoint();
  const float jitter = particles_->GetRadius();
  for (int i = 0; i < batch; ++i) {
    b2ParticleDef def;
    def.flags = b2_waterParticle | b2_viscousParticle | particleFlags_;
    const float dx = rng_.uniform(-jitter, jitter), dy = rng_.uniform(-jitter, jitter); // in this order on every compiler
    def.position = at + b2Vec2(dx, dy);
    def.color = grownTint(rng_);
    def.userData = newTag(meals_);
    particles_->CreateParticle(def);
  }
  pendingParticles_ -= batch;
  cytoplasm_ += double(batch) * particleScale_ * particleScale_;
  if (area_) area_->addParticles(batch);
  if (int(links_.size()) < linkTarget(linkScale_)) insertLink();
}

int Amoeba::linkTarget(float linkScale) const {
  // Chain length grows with the square root of the cytoplasm, as a circle's perimeter with its area.
  const double links =
      initialLinks_ * std::sqrt(cytoplasm_ / initialParticles_) * membrane_ * heldRoomFactor() / linkScale;
  return std::max(8, int(std::lround(links)));
}

double Amoeba::heldRoomFactor() const {
  if (!area_ || held_ <= 0) return 1;
  return std::sqrt(double(area_->target()) / double(area_->target() - held_));
}

void Amoeba::holdInside(float area) {
  if (!area_) return;
  area_->addRoom(area);
  held_ += area;
  growMembrane();
}

int32_t Amoeba::particleTarget0(double base) const {
  return int32_t(std::lround(base / (double(particleScale_) * particleScale_)));
}

int32_t Amoeba::particleTarget(float particleScale) const {
  return int32_t(std::lround(cytoplasm_ / (double(particleScale) * particleScale)));
}

void Amoeba::reparameterize(float linkScale, float particleScale) {
  // The chain's rest perimeter belongs to the cytoplasm, not to the level: only how finely it is cut.
  const int links = linkTarget(linkScale);
  const double perimeter =
      double(initialLinks_) * initialRestLength_ * std::sqrt(cytoplasm_ / initialParticles_) * membrane_ * heldRoomFactor();
  const float rest = float(perimeter / links) * scale_;
  if (links != int(links_.size()) || rest != restLength_) rebuildChain(links, rest);
  linkScale_ = linkScale;

  const float radius = spec_.cytoplasm.particleRadius * particleScale * scale_;
  const int32_t target = particleTarget(particleScale);
  pendingParticles_ = int(std::lround(pendingParticles_ * double(particleScale_) * particleScale_ /
                                      (double(particleScale) * particleScale)));
  particleScale_ = particleScale;
  if (radius != particles_->GetRadius() || target != particles_->GetParticleCount()) rebuildParticles(radius, target);
  updateOutline();
}

void Amoeba::rebuildChain(int links, float restLength) {
  const size_t n = outline_.size();
  std::vector<float> along(n + 1, 0);
  for (size_t i = 0; i < n; ++i) along[i + 1] = along[i] + (outline_[(i + 1) % n] - outline_[i]).Length();
  const float perimeter = along[n];
  std::vector<b2Vec2> points;
  for (int k = 0, i = 0; k < links; ++k) {
    const float s = perimeter * float(k) / float(links);
    while (i + 1 < int(n) && along[size_t(i) + 1] < s) ++i;
    const float t = (s - along[size_t(i)]) / std::fmax(1e-6f, along[size_t(i) + 1] - along[size_t(i)]);
    points.push_back(outline_[size_t(i)] + t * (outline_[(size_t(i) + 1) % n] - outline_[size_t(i)]));
  }
  if (area_) area_->detach();
  unfolding_.clear(); // its bodies go, and with them the ropes
  for (b2Body* b : links_) world_.DestroyBody(b);
  links_.clear();
  restLength_ = restLength;
  for (const b2Vec2& p : points) links_.push_back(createLink(p));
  for (int i = 0; i < links; ++i) joinLinks(links_[size_t(i)], links_[size_t(i + 1) % size_t(links)]);
  parts_.assign(size_t(links), Part::Wing);
  if (area_) area_->attach(links_); // the target is kept
  updateOutline();
}

void Amoeba::rebuildParticles(float radius, int32_t target) {
  // A new particle system rather than DestroyParticle: LiquidFun destroys particles lazily, at
  // the next step, so a second change before a step would count (and copy) the dead ones.
  const float old = particles_->GetRadius();
  const int32 count = particles_->GetParticleCount();
  void* const* user = particles_->GetUserDataBuffer();
  std::vector<b2ParticleDef> keep;
  keep.reserve(size_t(std::max(count, target)));
  if (target < count) {
    // An even, seeded selection, so the tints (grown or not) keep their proportions.
    std::vector<int32> order(static_cast<size_t>(count));
    for (int32 i = 0; i < count; ++i) order[size_t(i)] = i;
    for (int32 i = count - 1; i > 0; --i) std::swap(order[size_t(i)], order[rng_.next() % uint32_t(i + 1)]);
    for (size_t k = size_t(target); k < order.size(); ++k)
      freeTags_.push_back(uint32_t(reinterpret_cast<uintptr_t>(user[order[k]])));
    order.resize(size_t(target));
    std::sort(order.begin(), order.end());
    for (int32 i : order) keep.push_back(particleDef(i));
  } else {
    for (int32 i = 0; i < count; ++i) keep.push_back(particleDef(i));
    for (int32 i = count; i < target && count > 0; ++i) {
      const int32 source = int32(rng_.next() % uint32_t(count));
      b2ParticleDef def = particleDef(source);
      const float dx = rng_.uniform(-0.5f, 0.5f), dy = rng_.uniform(-0.5f, 0.5f);
      def.position += radius * b2Vec2(dx, dy);
      def.userData = newTag(particleTag(source).generation);
      keep.push_back(def);
    }
  }
  world_.DestroyParticleSystem(particles_);
  particles_ = createParticles(radius);
  for (const b2ParticleDef& p : keep) particles_->CreateParticle(p);
  if (area_ && radius != old) area_->rescaleParticles(old, radius);
}

b2ParticleSystem* Amoeba::createParticles(float radius) const {
  b2ParticleSystemDef def;
  def.radius = radius;
  def.dampingStrength = spec_.cytoplasm.damping;
  def.viscousStrength = spec_.cytoplasm.viscosity;
  def.gravityScale = 0;
  return world_.CreateParticleSystem(&def);
}

b2ParticleDef Amoeba::particleDef(int32 i) const {
  b2ParticleDef def;
  def.flags = b2_waterParticle | b2_viscousParticle | particleFlags_;
  def.position = particles_->GetPositionBuffer()[i];
  def.velocity = particles_->GetVelocityBuffer()[i];
  def.color = particles_->GetColorBuffer()[i];
  def.userData = particles_->GetUserDataBuffer()[i];
  return def;
}

b2Vec2 Amoeba::insertionPoint(size_t at) const {
  const b2Vec2 pa = links_[at]->GetPosition(), pb = links_[(at + 1) % links_.size()]->GetPosition();
  b2Vec2 edge = pb - pa;
  const float len = edge.Normalize();
  // Outward (the chain is counter-clockwise), where both new joints start at their rest length.
  const float out = std::sqrt(std::fmax(0.0f, restLength_ * restLength_ - 0.25f * len * len));
  return 0.5f * (pa + pb) + out * b2Vec2(edge.y, -edge.x);
}

bool Amoeba::foldsFree(size_t at, b2Vec2 born) const {
  // Born out of a gap in a concave bend (a daughter's waist at the seam just cut), a link sticking
  // out at rest length can reach past the next links: its joints would cross the chain.
  std::vector<b2Vec2> o;
  o.reserve(links_.size() + 1);
  for (size_t k = 0; k < links_.size(); ++k) {
    o.push_back(links_[k]->GetPosition());
    if (k == at) o.push_back(born);
  }
  return isSimplePolygon(o.data(), o.size());
}

bool Amoeba::clearForLink(b2Vec2 at) const {
  // A link born overlapping an agar pellet, a platelet or a wall would shove it across the
  // chain: a pellet pressed on the front ends up inside without being absorbed.
  struct Query : b2QueryCallback {
    b2CircleShape circle;
    b2Transform where;
    uint32_t self = 0;
    bool hit = false;
    bool ReportFixture(b2Fixture* f) override {
      const b2Body* b = f->GetBody();
      if (kindOf(b) == Kind::Chain && idOf(b) == self) return true;
      hit = b2TestOverlap(&circle, 0, f->GetShape(), 0, where, b->GetTransform());
      return !hit;
    }
  } q;
  q.circle.m_radius = linkRadius();
  q.where.Set(at, 0);
  q.self = id_;
  b2AABB box;
  box.lowerBound = at - b2Vec2(q.circle.m_radius, q.circle.m_radius);
  box.upperBound = at + b2Vec2(q.circle.m_radius, q.circle.m_radius);
  world_.QueryAABB(&q, box);
  return !q.hit;
}

void Amoeba::insertLink(bool unfold) {
  // Between the two most distant neighbours whose gap is clear of other objects; the old
  // joints are replaced by two of the same length. With no clear gap it waits for a later step.
  const size_t n = links_.size();
  std::vector<std::pair<float, size_t>> gaps(n);
  for (size_t i = 0; i < n; ++i) gaps[i] = {-(links_[(i + 1) % n]->GetPosition() - links_[i]->GetPosition()).LengthSquared(), i};
  std::sort(gaps.begin(), gaps.end());
  for (const auto& gap : gaps)
    if (insertLinkAt(gap.second, unfold)) return;
}

bool Amoeba::insertLinkAt(size_t at, bool unfold) {
  const size_t n = links_.size();
  b2Body* a = links_[at];
  b2Body* b = links_[(at + 1) % n];
  const b2Vec2 born = unfold ? 0.5f * (a->GetPosition() + b->GetPosition()) : insertionPoint(at);
  if (!clearForLink(born) || !foldsFree(at, born)) return false;
  if (area_) area_->detach(); // it joins links 0 and 1 as well
  b2RopeJoint* kept = nullptr;
  for (b2JointEdge* e = a->GetJointList(); e;) {
    b2JointEdge* next = e->next;
    if (e->other == b && unfold && e->joint->GetType() == e_ropeJoint) kept = static_cast<b2RopeJoint*>(e->joint);
    else if (e->other == b) world_.DestroyJoint(e->joint);
    e = next;
  }
  if (kept) unfolding_.push_back(kept);
  b2Body* c = createLink(born);
  c->SetLinearVelocity(0.5f * (a->GetLinearVelocity() + b->GetLinearVelocity()));
  joinLinks(a, c);
  joinLinks(c, b);
  links_.insert(links_.begin() + long(at + 1), c);
  parts_.insert(parts_.begin() + long(at + 1), Part::Wing);
  if (area_) area_->attach(links_);
  updateOutline();
  return true;
}

void Amoeba::unfoldMembrane(bool canDraw, float dt) {
  const float most = 2 * restLength_;
  for (size_t i = 0; i < unfolding_.size();) {
    const float length = unfolding_[i]->GetMaxLength() + restLength_ * dt / kUnfoldTime;
    if (length < most) {
      unfolding_[i++]->SetMaxLength(length);
    } else {
      world_.DestroyJoint(unfolding_[i]);
      unfolding_.erase(unfolding_.begin() + long(i));
    }
  }
  if (canDraw && taut_ && maxStretch_ > 0.5f * (1 + spec_.chain.maxStretch)) insertLink(true);
}

void Amoeba::settleUnfolding() {
  for (b2RopeJoint* rope : unfolding_) world_.DestroyJoint(rope);
  unfolding_.clear();
}

void Amoeba::unjoin(b2Body* a, b2Body* b) {
  for (b2JointEdge* e = a->GetJointList(); e;) {
    b2JointEdge* next = e->next;
    if (e->other == b) world_.DestroyJoint(e->joint);
    e = next;
  }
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
    user[i] = newTag(0);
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

void Amoeba::drive(b2Vec2 goal, bool moving, float speedFactor) {
  // LiquidFun particles have no linear damping; without it the cytoplasm coasts and carries
  // the cell on after the push ends. Same form as Box2D's body damping.
  const float keep = 1.0f / (1.0f + timeStep_ * linearDamping_);
  b2Vec2* v = particles_->GetVelocityBuffer();
  for (int32 i = 0, n = particles_->GetParticleCount(); i < n; ++i) v[i] *= keep;

  goal_ = goal;
  moving_ = false;
  if (!moving || frozen || remodelling) return;
  b2Vec2 heading = goal - centroid_;
  const float distance = heading.Normalize();
  // A goal on the centroid has no direction; standing still is the only sensible answer.
  if (distance < 1e-3f) return;
  moving_ = true;
  partition(goal);
  const float speed = spec_.speed * speedFactor;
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
  float perimeter = 0;
  for (size_t i = 0; i < n; ++i) {
    const float len = (outline_[(i + 1) % n] - outline_[i]).Length();
    maxStretch_ = std::max(maxStretch_, len / restLength_);
    perimeter += len;
  }
  taut_ = perimeter > float(n) * restLength_;

  const int32 count = particles_->GetParticleCount();
  const b2Vec2* pos = particles_->GetPositionBuffer();
  bands_.build(outline_.data(), n);
  std::vector<uint32_t> now;
  for (int32 i = 0; i < count; ++i) {
    if (bands_.contains(pos[i])) continue;
    const uint32_t pid = particleTag(i).id;
    now.push_back(pid);
    if (!std::binary_search(outsideIds_.begin(), outsideIds_.end(), pid))
      events.push_back({EventType::ParticleLeaked, pid, pos[i].x, pos[i].y, ObjectKind::Particle, 0, id_});
  }
  std::sort(now.begin(), now.end());
  outsideIds_.swap(now);
}

int Amoeba::linkTargetForShare(double share) const {
  const double links = initialLinks_ * std::sqrt(share * cytoplasm_ / initialParticles_) / linkScale_;
  return std::max(8, int(std::lround(links)));
}

void Amoeba::setScale(float scale) {
  if (scale == scale_) return;
  const float ratio = scale / scale_;
  scale_ = scale;
  const b2Vec2 c = centroid_;
  for (b2Body* b : links_) {
    static_cast<b2CircleShape*>(b->GetFixtureList()->GetShape())->m_radius = linkRadius();
    b->ResetMassData();
    b->SetTransform(c + ratio * (b->GetPosition() - c), 0);
  }
  setRestLength(restLength_ * ratio);
  b2Vec2* pos = particles_->GetPositionBuffer();
  for (int32 i = 0, n = particles_->GetParticleCount(); i < n; ++i) pos[i] = c + ratio * (pos[i] - c);
  const float old = particles_->GetRadius();
  particles_->SetRadius(old * ratio);
  if (area_) area_->rescale(ratio * ratio);
  held_ *= ratio * ratio;
  updateOutline();
}

void Amoeba::setRestLength(float rest) {
  settleUnfolding();
  restLength_ = rest;
  for (b2Body* b : links_)
    for (b2JointEdge* e = b->GetJointList(); e; e = e->next) {
      if (e->joint->GetBodyA() != b) continue; // each joint once
      if (e->joint->GetType() == e_distanceJoint) static_cast<b2DistanceJoint*>(e->joint)->SetLength(cortexLength());
      else if (e->joint->GetType() == e_ropeJoint) static_cast<b2RopeJoint*>(e->joint)->SetMaxLength(restLength_);
    }
}

void Amoeba::setParticleFilter(bool on) {
  if ((particleFlags_ != 0) == on) return;
  particleFlags_ = on ? uint32(b2_fixtureContactFilterParticle) : 0;
  const uint32* flags = particles_->GetFlagsBuffer();
  for (int32 i = 0, n = particles_->GetParticleCount(); i < n; ++i)
    particles_->SetParticleFlags(i, on ? flags[i] | b2_fixtureContactFilterParticle : flags[i] & ~uint32(b2_fixtureContactFilterParticle));
}

void Amoeba::pull(b2Vec2 v) {
  for (b2Body* b : links_) b->SetLinearVelocity(v);
  b2Vec2* vel = particles_->GetVelocityBuffer();
  for (int32 i = 0, n = particles_->GetParticleCount(); i < n; ++i) vel[i] = v;
}

float Amoeba::area() const {
  const float r = particles_->GetRadius();
  return float(particles_->GetParticleCount()) * b2_pi * r * r;
}

} // namespace phago
