#include "world.h"

#include <algorithm>
#include <cmath>

#include "phago.h"
#include "placement.h"
#include "rng.h"

namespace phago {

constexpr size_t kMaxEventsPerCall = 1024;

World::World(const SceneSpec& scene)
    : scene_(scene), world_(b2Vec2(0, 0)), absorption_(scene_.absorption, scene_.physics.timeStep) {
  world_.SetContactListener(&absorption_);
}

World::~World() {
  // Objects destroy their own bodies; they must go before world_.
  pop_.amoebas.clear();
  pop_.platelets.clear();
  pop_.rigidCells.clear();
  pop_.agar.clear();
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
    pop_.amoebas.push_back(std::make_unique<Amoeba>(world_, spec, physics, nextId_++, rng));
    Amoeba& a = *pop_.amoebas.back();
    if (spec.player) player_ = &a;
    else if (spec.wander) pop_.wanderers.emplace(a.id(), Wanderer(uint64_t(seed) << 32 | a.id(), dish_.min, dish_.max, scene_.wander));
    float keepClear = spec.radius + spec.chain.linkRadius;
    for (const auto& g : scene_.platelets) keepClear = std::max(keepClear, g.keepClear);
    placer.reserve(b2Vec2(spec.x, spec.y), keepClear);
  }
  if (player_) goal_ = player_->centroid();

  // The largest objects are placed first, while there is room.
  for (size_t gi = 0; gi < scene_.rigidCells.size(); ++gi) {
    const RigidCellGroupSpec& g = scene_.rigidCells[gi];
    auto add = [&](b2Vec2 c, float length) {
      const float angle = rng.uniform(0, 2 * b2_pi);
      pop_.rigidCells.push_back(std::make_unique<RigidCell>(world_, g, physics, c, length, angle, nextId_++));
      pop_.wanderers.emplace(pop_.rigidCells.back()->id(),
                             Wanderer(uint64_t(seed) << 32 | pop_.rigidCells.back()->id(), dish_.min, dish_.max, scene_.wander));
    };
    for (const auto& at : g.at) {
      const float length = rng.uniform(g.length.min, g.length.max);
      placer.reserve(b2Vec2(at.first, at.second), 0.5f * length);
      add(b2Vec2(at.first, at.second), length);
    }
    for (int i = 0; i < g.count; ++i) {
      const float length = rng.uniform(g.length.min, g.length.max);
      b2Vec2 c;
      if (!placer.place(rng, 0.5f * length, g.clearance, c)) {
        error = "scene: rigidCells[" + std::to_string(gi) + "].count: only " + std::to_string(i) + " of " +
                std::to_string(g.count) + " fit in the dish";
        return false;
      }
      add(c, length);
    }
  }
  for (size_t gi = 0; gi < scene_.platelets.size(); ++gi) {
    const PlateletGroupSpec& g = scene_.platelets[gi];
    for (const auto& at : g.at) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      placer.reserve(b2Vec2(at.first, at.second), r);
      pop_.platelets.push_back(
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
      pop_.platelets.push_back(std::make_unique<Platelet>(world_, g, physics, c, r, nextId_++, rng));
    }
  }

  for (size_t gi = 0; gi < scene_.agar.size(); ++gi) {
    const AgarGroupSpec& g = scene_.agar[gi];
    for (const auto& at : g.at) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      pop_.agar.push_back(std::make_unique<Agar>(world_, g, physics, b2Vec2(at.first, at.second), r, nextId_++));
    }
    for (int i = 0; i < g.count; ++i) {
      const float r = rng.uniform(g.radius.min, g.radius.max);
      b2Vec2 c;
      if (!placer.place(rng, r, 0.5f, c)) {
        error = "scene: agar[" + std::to_string(gi) + "].count: only " + std::to_string(i) + " of " +
                std::to_string(g.count) + " fit in the dish";
        return false;
      }
      pop_.agar.push_back(std::make_unique<Agar>(world_, g, physics, c, r, nextId_++));
    }
  }

  return true;
}

void World::setInput(b2Vec2 goal, uint32_t buttons) {
  goal_ = goal;
  buttons_ = buttons;
}

bool World::setQuality(const QualitySpec& q, std::string& error) {
  for (size_t i = 0; i < pop_.amoebas.size(); ++i) {
    const AmoebaSpec& a = pop_.amoebas[i]->spec();
    const float spacing = a.chain.linkSpacing * q.linkScale, radius = a.cytoplasm.particleRadius * q.particleScale;
    if (spacing * a.chain.maxStretch >= 2 * a.chain.linkRadius) {
      error = "quality: linkScale: amoebas[" + std::to_string(i) + "] would open gaps between its links";
      return false;
    }
    if (radius > a.chain.linkRadius) {
      error = "quality: particleScale: amoebas[" + std::to_string(i) + "] particles would exceed its links";
      return false;
    }
  }
  for (size_t i = 0; i < pop_.amoebas.size(); ++i) {
    const AmoebaSpec& a = pop_.amoebas[i]->spec();
    pop_.amoebas[i]->reparameterize(a.chain.linkSpacing * q.linkScale, a.cytoplasm.particleRadius * q.particleScale);
  }
  quality_ = q;
  absorption_.setTimeStep(timeStep());
  updateDetail();
  writeState();
  return true;
}

void World::setView(b2Vec2 centre, b2Vec2 halfExtent) {
  viewCentre_ = centre;
  viewHalf_ = halfExtent;
}

void World::updateDetail() {
  // Hysteresis: simplified beyond detailHysteresis times the detail distance, restored within it, so a
  // camera at the boundary does not make objects switch every step.
  auto distance = [&](b2Vec2 p) {
    const b2Vec2 d = b2Abs(p - viewCentre_) - viewHalf_;
    return b2Max(d, b2Vec2_zero).Length();
  };
  const float near = quality_.detailDistance, far = quality_.detailHysteresis * quality_.detailDistance;
  const Platelet::Model nearModel = quality_.plateletRings ? Platelet::Model::Ring : Platelet::Model::Disc;
  for (auto& p : pop_.platelets) {
    const float d = distance(p->kernel()->GetPosition()) - p->radius();
    if (d > far) p->setModel(Platelet::Model::Disc);
    else if (d < near) p->setModel(nearModel);
  }
  for (auto& r : pop_.rigidCells) {
    if (r->stage != Stage::Free) continue;
    const float d = distance(r->position()) - 0.5f * r->length();
    if (d > far && !r->dormant) r->setDormant(true);
    else if (d < near && r->dormant) r->setDormant(false);
  }
}

int World::fullDetailPlatelets() const {
  int n = 0;
  for (const auto& p : pop_.platelets) n += p->model() == Platelet::Model::Ring;
  return n;
}

void World::stepOnce() {
  const float dt = timeStep();
  updateDetail();
  for (auto& a : pop_.amoebas) {
    a->applyGrowth();
    const float speed = absorption_.consuming(*a) ? scene_.absorption.consumeSlowdown : 1.0f;
    if (a.get() == player_) {
      a->drive(goal_, buttons_ & PHAGO_BUTTON_MOVE, speed);
    } else {
      auto ai = pop_.wanderers.find(a->id());
      if (ai == pop_.wanderers.end()) a->drive(a->centroid(), false);
      else a->drive(ai->second.goal(a->centroid(), dt), true, speed);
    }
  }
  // A rigid cell loses its own mobility from the start of its absorption (thesis 3.1.3).
  for (auto& r : pop_.rigidCells)
    if (r->stage == Stage::Free && !r->dormant) r->drive(pop_.wanderers.at(r->id()).goal(r->position(), dt), 1);
  for (auto& p : pop_.platelets) p->pull();
  absorption_.beforeStep(pop_);
  const PhysicsSpec& ph = scene_.physics;
  world_.Step(dt, quality_.velocityIterations ? quality_.velocityIterations : ph.velocityIterations,
              quality_.positionIterations ? quality_.positionIterations : ph.positionIterations,
              quality_.particleIterations ? quality_.particleIterations : ph.particleIterations);
  for (auto& a : pop_.amoebas) a->measure(events_);
  absorption_.afterStep(pop_, (buttons_ & PHAGO_BUTTON_CONSUME) ? player_ : nullptr, world_, events_);
  ++frame_;
  time_ += dt;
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
  for (const auto& a : pop_.amoebas) n += a->outside();
  return n;
}

int32_t World::particleCount() const {
  int32_t n = 0;
  for (const auto& a : pop_.amoebas) n += a->particleCount();
  return n;
}

void World::writeState() {
  StateBuffer& s = state_;
  s.begin();
  s.setU32(header::kFrame, frame_);
  s.setF32(header::kTime, float(time()));
  s.setF32(header::kTimeStep, timeStep());
  s.setU32(header::kPlayer, uint32_t(-1));
  s.setU32(header::kBodies, uint32_t(dynamicBodies()));
  s.setU32(header::kOutside, particlesOutside());
  s.setF32(header::kBoundsMinX, dish_.min.x);
  s.setF32(header::kBoundsMinY, dish_.min.y);
  s.setF32(header::kBoundsMaxX, dish_.max.x);
  s.setF32(header::kBoundsMaxY, dish_.max.y);
  s.setU32(header::kParticleCount, uint32_t(particleCount()));
  s.setU32(header::kImproper, absorption_.improperEntries());
  s.setU32(header::kFullDetailPlatelets, uint32_t(fullDetailPlatelets()));
  uint32_t dormant = 0;
  for (const auto& r : pop_.rigidCells) dormant += r->dormant;
  s.setU32(header::kDormantRigidCells, dormant);
  s.setU32(header::kSubsteps, uint32_t(quality_.substeps));

  auto vertex = [&](b2Vec2 v) {
    uint32_t* r = s.record();
    StateBuffer::put(r, v.x);
    StateBuffer::put(r + 1, v.y);
  };
  s.open(kVertices);
  for (const auto& a : pop_.amoebas)
    for (const b2Vec2& v : a->outline()) vertex(v);
  for (const auto& p : pop_.platelets)
    for (int i = 0; i < p->vertexCount(); ++i) vertex(p->vertex(i));
  for (const auto& c : pop_.rigidCells)
    for (const b2Body* b : c->outer()) vertex(b->GetPosition());

  s.open(kAmoebas);
  uint32_t firstVertex = 0, firstParticle = 0;
  for (size_t i = 0; i < pop_.amoebas.size(); ++i) {
    const Amoeba& a = *pop_.amoebas[i];
    if (&a == player_) s.setU32(header::kPlayer, uint32_t(i));
    uint32_t absorbedAgar = 0, absorbedRigid = 0;
    for (const auto& g : pop_.agar) absorbedAgar += g->owner == a.id() && g->stage >= Stage::Absorbed;
    for (const auto& c : pop_.rigidCells) absorbedRigid += c->owner == a.id() && c->stage >= Stage::Absorbed;
    uint32_t* r = s.record();
    r[0] = a.id();
    r[1] = firstVertex;
    r[2] = uint32_t(a.outline().size());
    r[3] = firstParticle;
    r[4] = uint32_t(a.particleCount());
    StateBuffer::put(r + 5, a.centroid().x);
    StateBuffer::put(r + 6, a.centroid().y);
    StateBuffer::put(r + 7, a.area());
    StateBuffer::put(r + 8, a.spec().chain.linkRadius);
    r[9] = a.outside();
    r[10] = (a.isPlayer() ? 1u : 0u) | (a.moving() ? 2u : 0u) | (absorption_.consuming(a) ? 4u : 0u) |
            (a.frozen ? 8u : 0u);
    StateBuffer::put(r + 11, a.goal().x);
    StateBuffer::put(r + 12, a.goal().y);
    StateBuffer::put(r + 13, a.maxStretch());
    r[14] = absorbedAgar;
    r[15] = absorbedRigid;
    r[16] = a.consumedAgar;
    r[17] = a.consumedRigid;
    StateBuffer::put(r + 18, a.consumedArea);
    r[19] = uint32_t(a.initialParticles());
    firstVertex += r[2];
    firstParticle += r[4];
  }

  s.open(kSoftBodies);
  for (const auto& p : pop_.platelets) {
    uint32_t* r = s.record();
    r[0] = p->id();
    r[1] = 0;
    r[2] = firstVertex;
    r[3] = uint32_t(p->vertexCount());
    StateBuffer::put(r + 4, p->kernel()->GetPosition().x);
    StateBuffer::put(r + 5, p->kernel()->GetPosition().y);
    StateBuffer::put(r + 6, p->kernelRadius());
    StateBuffer::put(r + 7, p->satelliteRadius());
    StateBuffer::put(r + 8, p->kernel()->GetAngle());
    StateBuffer::put(r + 9, p->anchor().x);
    StateBuffer::put(r + 10, p->anchor().y);
    StateBuffer::put(r + 11, p->restRadius());
    StateBuffer::put(r + 14, 1.0f);
    firstVertex += r[3];
  }
  for (const auto& c : pop_.rigidCells) {
    uint32_t* r = s.record();
    const b2Vec2 k = c->kernel()->GetPosition();
    b2Vec2 heading = c->outer()[size_t(c->front())]->GetPosition() - k;
    heading.Normalize();
    r[0] = c->id();
    r[1] = 1;
    r[2] = firstVertex;
    r[3] = uint32_t(c->outer().size());
    StateBuffer::put(r + 4, k.x);
    StateBuffer::put(r + 5, k.y);
    StateBuffer::put(r + 6, c->kernelRadius());
    StateBuffer::put(r + 7, c->satelliteRadius());
    StateBuffer::put(r + 8, c->kernel()->GetAngle());
    StateBuffer::put(r + 9, heading.x);
    StateBuffer::put(r + 10, heading.y);
    StateBuffer::put(r + 11, 0.5f * c->length() * c->scale());
    r[12] = uint32_t(c->front());
    r[13] = uint32_t(c->stage);
    StateBuffer::put(r + 14, c->scale());
    r[15] = (player_ && absorption_.canAbsorb(pop_, *player_, *c) ? 1u : 0u) | (c->improperlyInside ? 2u : 0u);
    firstVertex += r[3];
  }

  s.open(kAgarSection);
  for (const auto& g : pop_.agar) {
    uint32_t* r = s.record();
    StateBuffer::put(r, g->position().x);
    StateBuffer::put(r + 1, g->position().y);
    StateBuffer::put(r + 2, g->radius * g->scale());
    r[3] = g->id();
    r[4] = uint32_t(g->stage);
    r[5] = g->owner;
  }

  s.open(kParticles);
  for (const auto& a : pop_.amoebas) {
    const b2ParticleSystem& ps = a->particles();
    const b2Vec2* pos = ps.GetPositionBuffer();
    const b2ParticleColor* color = ps.GetColorBuffer();
    void* const* user = ps.GetUserDataBuffer();
    const float radius = ps.GetRadius();
    for (int32 i = 0; i < ps.GetParticleCount(); ++i) {
      uint32_t* r = s.record();
      StateBuffer::put(r, pos[i].x);
      StateBuffer::put(r + 1, pos[i].y);
      const uint32_t id = uint32_t(reinterpret_cast<uintptr_t>(user[i]));
      StateBuffer::put(r + 2, radius * particleSizeFactor(id));
      r[3] = uint32_t(color[i].r) | uint32_t(color[i].g) << 8 | uint32_t(color[i].b) << 16 | uint32_t(color[i].a) << 24;
      r[4] = id;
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
    r[4] = uint32_t(e.kind);
    StateBuffer::put(r + 5, e.size);
    r[6] = e.cell;
  }
  s.finish();
}

} // namespace phago
