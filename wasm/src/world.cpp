#include "world.h"

#include <algorithm>
#include <cmath>

#include "phago.h"
#include "placement.h"
#include "rng.h"

namespace phago {

constexpr size_t kMaxEventsPerCall = 1024;

World::World(const SceneSpec& scene) : scene_(scene), world_(b2Vec2(0, 0)) {}

World::~World() {
  // Objects destroy their own bodies; they must go before world_.
  amoebas_.clear();
  platelets_.clear();
}

std::unique_ptr<World> World::create(const SceneSpec& scene, uint32_t seed, std::string& error) {
  std::unique_ptr<World> w(new World(scene));
  if (!w->populate(seed, error)) return nullptr;
  w->writeState();
  return w;
}

bool World::populate(uint32_t seed, std::string& error) {
  Rng rng(seed);
  const PhysicsSpec& physics = scene_.physics;
  dish_ = createDish(world_, scene_.dish);

  float largest = 1;
  for (const auto& g : scene_.platelets) largest = std::max(largest, g.radius.max + g.clearance);
  Placer placer(dish_.min, dish_.max, 2 * largest);

  for (const AmoebaSpec& spec : scene_.amoebas) {
    amoebas_.push_back(std::make_unique<Amoeba>(world_, spec, physics, nextId_++, rng));
    if (spec.player) player_ = amoebas_.back().get();
    float keepClear = spec.radius + spec.chain.linkRadius;
    for (const auto& g : scene_.platelets) keepClear = std::max(keepClear, g.keepClear);
    placer.reserve(b2Vec2(spec.x, spec.y), keepClear);
  }
  if (player_) goal_ = player_->centroid();

  for (size_t gi = 0; gi < scene_.platelets.size(); ++gi) {
    const PlateletGroupSpec& g = scene_.platelets[gi];
    for (const auto& at : g.at) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      placer.reserve(b2Vec2(at.first, at.second), r);
      platelets_.push_back(
          std::make_unique<Platelet>(world_, g, physics, b2Vec2(at.first, at.second), r, nextId_++, rng));
    }
    for (int i = 0; i < g.count; ++i) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      b2Vec2 c;
      if (!placer.place(rng, r, g.clearance, c)) {
        error = "scene: platelets[" + std::to_string(gi) + "].count: only " + std::to_string(i) + " of " +
                std::to_string(g.count) + " fit in the dish";
        return false;
      }
      platelets_.push_back(std::make_unique<Platelet>(world_, g, physics, c, r, nextId_++, rng));
    }
  }

  for (size_t gi = 0; gi < scene_.agar.size(); ++gi) {
    const AgarGroupSpec& g = scene_.agar[gi];
    for (const auto& at : g.at) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      agar_.push_back(createAgar(world_, g, physics, b2Vec2(at.first, at.second), r, nextId_++));
    }
    for (int i = 0; i < g.count; ++i) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      b2Vec2 c;
      if (!placer.place(rng, r, 0.5f, c)) {
        error = "scene: agar[" + std::to_string(gi) + "].count: only " + std::to_string(i) + " of " +
                std::to_string(g.count) + " fit in the dish";
        return false;
      }
      agar_.push_back(createAgar(world_, g, physics, c, r, nextId_++));
    }
  }
  return true;
}

void World::setInput(b2Vec2 goal, uint32_t buttons) {
  goal_ = goal;
  buttons_ = buttons;
}

void World::stepOnce() {
  for (auto& a : amoebas_) a->drive(a.get() == player_ ? goal_ : a->centroid(), a.get() == player_ && (buttons_ & PHAGO_BUTTON_MOVE));
  for (auto& p : platelets_) p->pull();
  const PhysicsSpec& ph = scene_.physics;
  world_.Step(ph.timeStep, ph.velocityIterations, ph.positionIterations, ph.particleIterations);
  for (auto& a : amoebas_) a->measure(events_);
  ++frame_;
}

void World::step(int steps) {
  events_.clear();
  for (int i = 0; i < steps; ++i) stepOnce();
  writeState();
}

int World::dynamicBodies() const {
  int n = 0;
  for (const b2Body* b = world_.GetBodyList(); b; b = b->GetNext()) n += b->GetType() == b2_dynamicBody;
  return n;
}

uint32_t World::particlesOutside() const {
  uint32_t n = 0;
  for (const auto& a : amoebas_) n += a->outside();
  return n;
}

int32_t World::particleCount() const {
  int32_t n = 0;
  for (const auto& a : amoebas_) n += a->particleCount();
  return n;
}

void World::writeState() {
  StateBuffer& s = state_;
  s.begin();
  s.setU32(header::kFrame, frame_);
  s.setF32(header::kTime, float(time()));
  s.setF32(header::kTimeStep, scene_.physics.timeStep);
  s.setU32(header::kPlayer, uint32_t(-1));
  s.setU32(header::kBodies, uint32_t(dynamicBodies()));
  s.setU32(header::kOutside, particlesOutside());
  s.setF32(header::kBoundsMinX, dish_.min.x);
  s.setF32(header::kBoundsMinY, dish_.min.y);
  s.setF32(header::kBoundsMaxX, dish_.max.x);
  s.setF32(header::kBoundsMaxY, dish_.max.y);
  s.setU32(header::kParticleCount, uint32_t(particleCount()));

  s.open(kVertices);
  for (const auto& a : amoebas_)
    for (const b2Vec2& v : a->outline()) {
      uint32_t* r = s.record();
      StateBuffer::put(r, v.x);
      StateBuffer::put(r + 1, v.y);
    }
  for (const auto& p : platelets_)
    for (const b2Body* b : p->satellites()) {
      uint32_t* r = s.record();
      StateBuffer::put(r, b->GetPosition().x);
      StateBuffer::put(r + 1, b->GetPosition().y);
    }

  s.open(kAmoebas);
  uint32_t vertex = 0, particle = 0;
  for (size_t i = 0; i < amoebas_.size(); ++i) {
    const Amoeba& a = *amoebas_[i];
    if (&a == player_) s.setU32(header::kPlayer, uint32_t(i));
    uint32_t* r = s.record();
    r[0] = a.id();
    r[1] = vertex;
    r[2] = uint32_t(a.outline().size());
    r[3] = particle;
    r[4] = uint32_t(a.particleCount());
    StateBuffer::put(r + 5, a.centroid().x);
    StateBuffer::put(r + 6, a.centroid().y);
    StateBuffer::put(r + 7, a.area());
    StateBuffer::put(r + 8, a.spec().chain.linkRadius);
    r[9] = a.outside();
    r[10] = (a.isPlayer() ? 1u : 0u) | (a.moving() ? 2u : 0u);
    StateBuffer::put(r + 11, a.goal().x);
    StateBuffer::put(r + 12, a.goal().y);
    StateBuffer::put(r + 13, a.maxStretch());
    vertex += r[2];
    particle += r[4];
  }

  s.open(kSoftBodies);
  for (const auto& p : platelets_) {
    uint32_t* r = s.record();
    r[0] = p->id();
    r[1] = 0;
    r[2] = vertex;
    r[3] = uint32_t(p->satellites().size());
    StateBuffer::put(r + 4, p->kernel()->GetPosition().x);
    StateBuffer::put(r + 5, p->kernel()->GetPosition().y);
    StateBuffer::put(r + 6, p->kernelRadius());
    StateBuffer::put(r + 7, p->satelliteRadius());
    StateBuffer::put(r + 8, p->kernel()->GetAngle());
    StateBuffer::put(r + 9, p->anchor().x);
    StateBuffer::put(r + 10, p->anchor().y);
    StateBuffer::put(r + 11, p->restRadius());
    vertex += r[3];
  }

  s.open(kAgarSection);
  for (const Agar& g : agar_) {
    uint32_t* r = s.record();
    StateBuffer::put(r, g.body->GetPosition().x);
    StateBuffer::put(r + 1, g.body->GetPosition().y);
    StateBuffer::put(r + 2, g.radius);
    r[3] = g.id;
  }

  s.open(kParticles);
  for (const auto& a : amoebas_) {
    const b2ParticleSystem& ps = a->particles();
    const b2Vec2* pos = ps.GetPositionBuffer();
    const b2ParticleColor* color = ps.GetColorBuffer();
    void* const* user = ps.GetUserDataBuffer();
    const float radius = ps.GetRadius();
    for (int32 i = 0; i < ps.GetParticleCount(); ++i) {
      uint32_t* r = s.record();
      StateBuffer::put(r, pos[i].x);
      StateBuffer::put(r + 1, pos[i].y);
      StateBuffer::put(r + 2, radius * particleSizeFactor(uint32_t(reinterpret_cast<uintptr_t>(user[i]))));
      r[3] = uint32_t(color[i].r) | uint32_t(color[i].g) << 8 | uint32_t(color[i].b) << 16 | uint32_t(color[i].a) << 24;
    }
  }

  s.open(kEvents);
  // A storm of events (thousands of leaks in a broken scene) must not balloon the buffer.
  const size_t shown = std::min(events_.size(), kMaxEventsPerCall);
  for (size_t i = 0; i < shown; ++i) {
    const Event& e = events_[i];
    uint32_t* r = s.record();
    r[0] = uint32_t(e.type);
    r[1] = e.subject;
    StateBuffer::put(r + 2, e.x);
    StateBuffer::put(r + 3, e.y);
  }
  s.finish();
}

} // namespace phago
