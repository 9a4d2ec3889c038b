#include "world.h"

#include <algorithm>
#include <cmath>

#include "chemotaxis.h"
#include "phago.h"
#include "placement.h"
#include "rng.h"

namespace phago {

World::World(const SceneSpec& scene)
    : scene_(scene), world_(b2Vec2(0, 0)), absorption_(scene_.absorption, scene_.physics.timeStep),
      division_(scene_.division) {
  world_.SetContactListener(&absorption_);
}

World::~World() {
  // Objects destroy their own bodies; they must go before world_.
  pop_.amoebas.clear();
  pop_.platelets.clear();
  pop_.rigidCells.clear();
  pop_.agar.clear();
  pop_.bacteria.clear();
}

std::unique_ptr<World> World::create(const SceneSpec& scene, uint32_t seed, std::string& error) {
  std::unique_ptr<World> w(new World(scene));
  if (!w->populate(seed, error)) return nullptr;
  w->writeState();
  return w;
}

bool World::populate(uint32_t seed, std::string& error) {
  Rng rng(seed);
  seed_ = seed;
  const PhysicsSpec& physics = scene_.physics;
  // The walls are built last: four long boxes inserted first into Box2D's dynamic tree skew
  // every later insertion (tree quality 509 -> 2070 with 1,000 platelets, 7x the build time).
  dish_ = dishBounds(scene_.dish);

  float largest = 1;
  for (const auto& g : scene_.platelets) largest = std::max(largest, g.radius.max + g.clearance);
  Placer placer(dish_.min, dish_.max, 2 * largest);

  for (const AmoebaSpec& spec : scene_.amoebas) {
    pop_.amoebas.push_back(std::make_unique<Amoeba>(world_, spec, physics, nextId_++, rng, particleIds_));
    Amoeba& a = *pop_.amoebas.back();
    if (spec.player) player_ = &a;
    else if (spec.wander) pop_.wanderers.emplace(a.id(), Wanderer(uint64_t(seed) << 32 | a.id(), dish_.min, dish_.max, scene_.wander));
    float keepClear = spec.radius + spec.chain.linkRadius;
    for (const auto& g : scene_.platelets) keepClear = std::max(keepClear, g.keepClear);
    placer.reserve(b2Vec2(spec.x, spec.y), keepClear);
  }
  if (player_) goal_ = player_->centroid();
  // An engulfed cell's particles pass through its captor's links, a digester's through the
  // kernel it digests (absorption.cpp).
  world_.SetContactFilter(&absorption_);
  // Objects given by position are reserved first, at their largest size (as positions.cpp
  // checks them), so no object placed by count lands on one of any kind.
  for (const auto& g : scene_.rigidCells)
    for (const auto& at : g.at) placer.reserve(b2Vec2(at.first, at.second), 0.5f * g.length.max);
  for (const auto& g : scene_.platelets)
    for (const auto& at : g.at) placer.reserve(b2Vec2(at.first, at.second), g.radius.max);
  for (const auto& g : scene_.agar)
    for (const auto& at : g.at) placer.reserve(b2Vec2(at.first, at.second), g.radius.max);
  for (const auto& g : scene_.bacteria)
    for (const auto& at : g.at) placer.reserve(b2Vec2(at.first, at.second), 0.5f * g.length);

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
      add(b2Vec2(at.first, at.second), rng.uniform(g.length.min, g.length.max));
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
  for (size_t gi = 0; gi < scene_.bacteria.size(); ++gi) {
    const BacteriaGroupSpec& g = scene_.bacteria[gi];
    auto add = [&](b2Vec2 c) {
      const float angle = rng.uniform(0, 2 * b2_pi);
      const uint32_t id = nextId_++;
      pop_.bacteria.push_back(
          std::make_unique<Bacterium>(world_, g, int(gi), physics, c, angle, id, uint64_t(seed) << 32 | id));
    };
    for (const auto& at : g.at) add(b2Vec2(at.first, at.second));
    for (int i = 0; i < g.count; ++i) {
      b2Vec2 c;
      if (!placer.place(rng, 0.5f * g.length, g.clearance, c)) {
        error = "scene: bacteria[" + std::to_string(gi) + "].count: only " + std::to_string(i) + " of " +
                std::to_string(g.count) + " fit in the dish";
        return false;
      }
      add(c);
    }
  }
  dish_ = createDish(world_, scene_.dish);
  if (scene_.chemistry.enabled) chemistry_ = std::make_unique<ChemicalField>(scene_.chemistry, dish_.min, dish_.max);

  // Pair the new proxies now, as the first step would: Box2D's move buffer then holds nothing,
  // so destroying bodies before the first step (a quality change, a destroy) is not quadratic
  // (each destroyed proxy scans the buffer). The same pairs, in the same order, as the first step.
  const_cast<b2ContactManager&>(world_.GetContactManager()).FindNewContacts();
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
  division_.release(world_, pop_); // the furrows' joints name links the new level replaces
  for (auto& a : pop_.amoebas) a->reparameterize(q.linkScale, q.particleScale);
  division_.rebind(pop_, world_);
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
    const Platelet::Model model = d > far ? Platelet::Model::Disc : d < near ? nearModel : p->model();
    // A ring keeps its detail while its disc would overlap a cell (platelet.h). Kept only while a
    // cell touched it, a ring dented by a rival that had just drawn back became its disc there, and
    // the rival's links were pushed to 1.27x (30-minute survival soak, medium).
    if (model == Platelet::Model::Disc && p->model() == Platelet::Model::Ring && p->discWouldTouchACell()) continue;
    p->setModel(model);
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

float World::inclusions(uint32_t cell) const {
  // What is being digested is left out: its ring shrinks, and room held for it would fill with
  // cytoplasm that crowds in and pushes a paramecium's kernel out of its ring (GreedyFeeding).
  float area = 0;
  auto add = [&](const auto& o) {
    if (o.owner == cell && (o.stage == Stage::Absorbing || o.stage == Stage::Absorbed))
      area += o.area() * o.scale() * o.scale();
  };
  for (const auto& g : pop_.agar) add(*g);
  for (const auto& r : pop_.rigidCells) add(*r);
  for (const auto& b : pop_.bacteria) add(*b);
  return area;
}

void World::stepOnce() {
  const float dt = timeStep();
  updateDetail();
  const bool split = (buttons_ & PHAGO_BUTTON_SPLIT) != 0;
  division_.beforeStep(pop_, world_, split && !splitHeld_, goal_, time_);
  splitHeld_ = split;
  for (auto& a : pop_.amoebas) {
    if (a->stage == Stage::Free) a->applyGrowth(); // an engulfed cell only shrinks
    a->unfoldMembrane(a->stage == Stage::Free && !a->remodelling, dt);
    a->holdInclusions(inclusions(a->id()));
    const float speed = absorption_.consuming(*a) ? scene_.absorption.consumeSlowdown : 1.0f;
    if (a->isPlayer()) {
      a->drive(goal_, buttons_ & PHAGO_BUTTON_MOVE, speed);
    } else if (a->isRival()) {
      a->drive(rivalGoal(*a, dt), true, speed);
    } else {
      // A cell that senses its attractant crawls up the gradient; with no signal it wanders.
      const ChemotaxisSpec& sense = a->spec().chemotaxis;
      const b2Vec2 up = chemistry_ && sense.attractant >= 0
                            ? chemotaxisDirection(*a, *chemistry_, sense.attractant, sense.sensitivity)
                            : b2Vec2_zero;
      auto ai = pop_.wanderers.find(a->id());
      if (up.LengthSquared() > 0) a->drive(a->centroid() + 2 * a->spec().radius * up, true, speed);
      else if (ai == pop_.wanderers.end()) a->drive(a->centroid(), false);
      else a->drive(ai->second.goal(a->centroid(), dt), true, speed);
    }
  }
  // A rigid cell loses its own mobility from the start of its absorption (thesis 3.1.3).
  for (auto& r : pop_.rigidCells)
    if (r->stage == Stage::Free && !r->dormant) r->drive(rigidGoal(*r, dt), 1);
  for (auto& p : pop_.platelets) p->pull();
  for (auto& b : pop_.bacteria) b->swim(dt, chemistry_.get());
  absorption_.beforeStep(pop_);
  const PhysicsSpec& ph = scene_.physics;
  world_.Step(dt, quality_.velocityIterations ? quality_.velocityIterations : ph.velocityIterations,
              quality_.positionIterations ? quality_.positionIterations : ph.positionIterations,
              quality_.particleIterations ? quality_.particleIterations : ph.particleIterations);
  for (auto& a : pop_.amoebas) a->measure(events_);
  const size_t before = events_.size();
  absorption_.afterStep(pop_, (buttons_ & PHAGO_BUTTON_CONSUME) != 0, world_, events_);
  // Survival: rivals grow as the player's cells do.
  if (scene_.hunt.growWithPlayer > 0 && player_)
    for (size_t i = before; i < events_.size(); ++i)
      if (const Amoeba* eater = pop_.amoeba(events_[i].cell);
            events_[i].type == EventType::Consumed && eater && eater->isPlayer())
        for (auto& a : pop_.amoebas)
          if (a->isRival() && a->stage == Stage::Free)
            a->grow(scene_.hunt.growWithPlayer * absorption_.growthFor(events_[i].kind, events_[i].size));
  stepBacteria(dt);
  const size_t divisions = events_.size();
  division_.afterStep(pop_, world_, nextId_, dt, time_ + dt, events_);
  // An AI cell's daughter wanders on an AI of its own, seeded as every other cell's is.
  for (size_t i = divisions; i < events_.size(); ++i)
    if (const Amoeba* d = pop_.amoeba(events_[i].subject);
          events_[i].type == EventType::Divided && d && !d->isPlayer() && d->spec().wander)
      pop_.wanderers.emplace(d->id(), Wanderer(uint64_t(seed_) << 32 | d->id(), dish_.min, dish_.max, scene_.wander));
  ++frame_;
  time_ += dt;
}

b2Vec2 World::rivalGoal(const Amoeba& rival, float dt) {
  const b2Vec2 c = rival.centroid();
  float best = scene_.hunt.sight * scene_.hunt.sight;
  b2Vec2 target = c;
  auto consider = [&](b2Vec2 p) {
    const float d = (p - c).LengthSquared();
    if (d < best) best = d, target = p;
  };
  // A little past the target, so the front stays pressed on it until it is taken.
  auto past = [&]() {
    b2Vec2 ahead = target - c;
    ahead.Normalize();
    return target + 2 * ahead;
  };
  // A cell it could engulf, in sight, first; then up its attractant's gradient (its front and
  // rear links compared, chemotaxis.h) to bacteria; then the nearest food in sight; else it wanders.
  for (const auto& a : pop_.amoebas)
    if (absorption_.canEngulf(pop_, rival, *a)) consider(a->centroid());
  if (target != c) return past();
  const ChemotaxisSpec& sense = rival.spec().chemotaxis;
  const b2Vec2 up = chemistry_ && sense.attractant >= 0
                        ? chemotaxisDirection(rival, *chemistry_, sense.attractant, sense.sensitivity)
                        : b2Vec2_zero;
  if (up.LengthSquared() > 0) return c + 2 * rival.spec().radius * up;
  for (const auto& a : pop_.agar)
    if (a->stage == Stage::Free) consider(a->position());
  for (const auto& b : pop_.bacteria)
    if (b->stage == Stage::Free) consider(b->position());
  for (const auto& r : pop_.rigidCells)
    if (absorption_.canAbsorb(pop_, rival, *r)) consider(r->position());
  if (target != c) return past();
  auto ai = pop_.wanderers.find(rival.id());
  return ai == pop_.wanderers.end() ? c : ai->second.goal(c, dt);
}

b2Vec2 World::rigidGoal(const RigidCell& cell, float dt) {
  const b2Vec2 wander = pop_.wanderers.at(cell.id()).goal(cell.position(), dt);
  if (scene_.hunt.avoid <= 0) return wander;
  // The avoidance reaction: a cell that could absorb it, heading its way and close, is fled.
  const b2Vec2 p = cell.position();
  float best = b2_maxFloat;
  b2Vec2 away(0, 0);
  for (const auto& a : pop_.amoebas) {
    if (!a->moving() || !absorption_.canAbsorb(pop_, *a, cell)) continue;
    const b2Vec2 from = p - a->centroid();
    const float gap = from.Length() - std::sqrt(a->area() / b2_pi) - 0.5f * cell.length();
    if (gap > scene_.hunt.avoid || gap >= best || b2Dot(a->goal() - a->centroid(), from) <= 0) continue;
    best = gap;
    away = from;
  }
  if (best == b2_maxFloat) return wander;
  away.Normalize();
  return p + 20 * away;
}

void World::stepBacteria(float dt) {
  // Free bacteria release their attractant, then the field diffuses and decays.
  if (chemistry_) {
    for (const auto& b : pop_.bacteria)
      if (b->stage == Stage::Free && b->spec().release > 0)
        chemistry_->deposit(b->position(), b->spec().release * dt, b->spec().releases);
    chemistry_->step(dt);
  }
  if (pop_.bacteria.empty()) return;
  // Division, in id order, while the group is below its cap; a bacterium whose timer has run out
  // waits (for room, or for the population to fall) and divides as soon as it can.
  std::vector<int> living(scene_.bacteria.size(), 0);
  for (const auto& b : pop_.bacteria) ++living[size_t(b->group())];
  const size_t n = pop_.bacteria.size(); // daughters born now divide on their own timers
  for (size_t i = 0; i < n; ++i) {
    Bacterium& b = *pop_.bacteria[i];
    if (!b.dueToDivide(dt) || b.stage != Stage::Free || living[size_t(b.group())] >= b.spec().cap) continue;
    if (divide(b)) ++living[size_t(b.group())];
  }
}

bool World::divide(Bacterium& mother) {
  // The daughter is born end to end with her mother, ahead or behind, where nothing else is.
  const BacteriaGroupSpec& g = mother.spec();
  const float gap = 0.1f * g.width;
  const b2Vec2 lo = dish_.min + b2Vec2(0.5f * g.length, 0.5f * g.length);
  const b2Vec2 hi = dish_.max - b2Vec2(0.5f * g.length, 0.5f * g.length);
  struct Query : b2QueryCallback {
    b2PolygonShape box;
    b2Transform where;
    bool hit = false;
    bool ReportFixture(b2Fixture* f) override {
      hit = b2TestOverlap(&box, 0, f->GetShape(), 0, where, f->GetBody()->GetTransform());
      return !hit;
    }
  };
  for (const float side : {1.0f, -1.0f}) {
    const b2Vec2 at = mother.position() + side * (g.length + gap) * mother.axis();
    if (at.x < lo.x || at.y < lo.y || at.x > hi.x || at.y > hi.y) continue;
    Query q;
    q.box.SetAsBox(0.5f * g.length, 0.5f * g.width);
    q.where.Set(at, mother.angle());
    b2AABB box;
    const float r = 0.5f * g.length;
    box.lowerBound = at - b2Vec2(r, r);
    box.upperBound = at + b2Vec2(r, r);
    world_.QueryAABB(&q, box);
    if (q.hit) continue;
    const uint32_t id = nextId_++;
    pop_.bacteria.push_back(std::make_unique<Bacterium>(world_, g, mother.group(), scene_.physics, at, mother.angle(),
                                                        id, mother.daughterSeed()));
    pop_.bacteria.back()->body()->SetLinearVelocity(mother.body()->GetLinearVelocity());
    mother.restartDivision();
    return true;
  }
  return false;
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
  const WorldFacts facts{frame_,
                         float(time()),
                         timeStep(),
                         dish_.min,
                         dish_.max,
                         uint32_t(dynamicBodies()),
                         particlesOutside(),
                         uint32_t(particleCount()),
                         uint32_t(fullDetailPlatelets()),
                         uint32_t(quality_.substeps),
                         player_,
                         !scene_.bacteria.empty(),
                         chemistry_.get()};
  phago::writeState(state_, pop_, absorption_, division_, events_, facts);
}

} // namespace phago
