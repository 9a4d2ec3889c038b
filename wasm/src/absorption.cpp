#include "absorption.h"

#include <algorithm>
#include <cmath>

#include "cell_geometry.h"

namespace phago {

namespace {

// Agar and bacteria pass the same gate (Agar and Bacterium have the same gate fields).
template <typename Pellet>
bool passes(const Pellet& a, const b2Body* link) {
  // A link inserted by growth or a level change while the gate is open may be born around
  // the agar; it must let it pass as the front links do, or the agar is caught between links.
  const uint32_t serial = Amoeba::linkSerial(link);
  return serial >= a.gateBorn || std::find(a.gated.begin(), a.gated.end(), serial) != a.gated.end();
}

template <typename Pellet>
bool inGate(const Amoeba& cell, const Pellet& a) {
  const float reach = a.reach() + cell.linkRadius();
  for (b2Body* link : cell.links())
    if ((link->GetPosition() - a.position()).LengthSquared() < reach * reach && passes(a, link)) return true;
  return false;
}

} // namespace

bool Absorption::canAbsorb(const Population& pop, const Amoeba& cell, const RigidCell& rigid) const {
  if (rigid.stage != Stage::Free || cell.frozen) return false;
  if (cell.area() < rules_.ratio * rigid.area()) return false;
  for (const auto& r : pop.rigidCells)
    if (r->owner == cell.id() && r->stage != Stage::Free) return false;
  return true;
}

bool Absorption::consuming(const Amoeba& cell) const {
  return std::find(consumingCells_.begin(), consumingCells_.end(), cell.id()) != consumingCells_.end();
}

bool Absorption::carriedIn(uint32_t cell, const Absorbable& held) const {
  if (held.stage < Stage::Absorbed) return false;
  const Amoeba* holder = pop_->amoeba(held.owner);
  if (!holder) return false;
  return (holder->owner == cell && (holder->stage == Stage::Absorbing || holder->crossing)) || carriedIn(cell, *holder);
}

bool Absorption::gated(b2Body* link, b2Body* other) const {
  // What an amoeba being taken in holds passes its captor's chain with it: held back there, a
  // paramecium a daughter of the player had swallowed kept the daughter across its captor's chain
  // while it was digested, pressed between the two (30-minute survival soak).
  const uint32_t cell = idOf(link);
  switch (kindOf(other)) {
  case Kind::Agar: {
    const Agar* a = pop_->agarById(idOf(other));
    return a && ((a->stage == Stage::Absorbing && a->owner == cell && passes(*a, link)) || carriedIn(cell, *a));
  }
  case Kind::Bacterium: {
    const Bacterium* a = pop_->bacterium(idOf(other));
    return a && ((a->stage == Stage::Absorbing && a->owner == cell && passes(*a, link)) || carriedIn(cell, *a));
  }
  case Kind::RigidCell: {
    const RigidCell* r = pop_->rigidCell(idOf(other));
    return r && (((r->stage == Stage::Absorbing || r->crossing) && r->owner == cell) || carriedIn(cell, *r));
  }
  case Kind::Chain: {
    const Amoeba* prey = pop_->amoeba(idOf(other));
    return prey && ((prey->owner == cell && (prey->stage == Stage::Absorbing || prey->crossing)) || carriedIn(cell, *prey));
  }
  case Kind::Platelet: {
    // An amoeba being engulfed passes over red cells (engulfing.cpp, Absorption::ShouldCollide),
    // until it is clear of its captor's chain.
    const Amoeba* prey = pop_->amoeba(cell);
    return prey && (prey->stage == Stage::Absorbing || prey->crossing);
  }
  default:
    return false;
  }
}

void Absorption::PreSolve(b2Contact* contact, const b2Manifold*) {
  if (!pop_) return;
  b2Body* a = contact->GetFixtureA()->GetBody();
  b2Body* b = contact->GetFixtureB()->GetBody();
  if (kindOf(a) == Kind::Chain && gated(a, b)) contact->SetEnabled(false);
  else if (kindOf(b) == Kind::Chain && gated(b, a)) contact->SetEnabled(false);
}

void Absorption::beforeStep(Population& pop) {
  pop_ = &pop;
  // An agar in the gate is moved in at the cell's own speed relative to the links it passes (or
  // out, if released), so it clears them in a bounded time whatever the chain does: links that
  // are the rear by now move inward at that speed too, and an agar drawn in at it in absolute
  // terms rode along with them until the gate gave up. Its velocity is set, not added to: added
  // every step it built up to about 25 times the cell's speed and struck the links beside the
  // gate hard enough to stretch them past their rope caps.
  auto drawIn = [&](auto& a) {
    if (a.stage != Stage::Absorbing) return;
    const Amoeba* cell = pop.amoeba(a.owner);
    b2Vec2 in = cell->centroid() - a.position();
    if (in.Normalize() < 1e-3f) return;
    const float reach = a.reach() + cell->linkRadius();
    b2Vec2 gate(0, 0);
    int passing = 0;
    for (b2Body* link : cell->links())
      if ((link->GetPosition() - a.position()).LengthSquared() < reach * reach && passes(a, link))
        gate += link->GetLinearVelocity(), ++passing;
    if (passing) gate *= 1.0f / float(passing);
    const float speed = (a.releasing ? -1.0f : 1.0f) * cell->spec().speed;
    a.body()->SetLinearVelocity(gate + speed * in);
  };
  for (auto& a : pop.agar) drawIn(*a);
  for (auto& b : pop.bacteria) drawIn(*b);
  for (const Swallow& s : swallows_) {
    RigidCell* r = pop.rigidCell(s.rigid);
    const Amoeba* cell = pop.amoeba(s.cell);
    const float left = std::fmax(rules_.rigidTime - s.elapsed, 0.25f * rules_.rigidTime);
    const float distance = (cell->centroid() - r->kernel()->GetPosition()).Length();
    r->pull(cell->centroid(), std::fmax(distance / left, 1.0f), rules_.rigidPullRate);
  }
  // One taken in across its owner's chain goes on in, no faster than the cell crawls.
  for (auto& r : pop.rigidCells) {
    const Amoeba* cell = r->crossing ? pop.amoeba(r->owner) : nullptr;
    if (cell) r->pull(cell->centroid(), cell->spec().speed, rules_.rigidPullRate);
  }
  pullEngulfed(pop);
}

void Absorption::afterStep(Population& pop, bool playerConsumes, b2World& world, EventList& events) {
  pop_ = &pop;
  findCandidates(pop, events);
  settleAgar(pop, events);
  settleRigid(pop, events);
  settleEngulf(pop, events);
  consume(pop, playerConsumes, events);
  checkImproper(pop, world, events);
}

void Absorption::findCandidates(Population& pop, EventList& events) {
  for (Candidate& c : candidates_) c.seen = false;
  for (const auto& cellPtr : pop.amoebas) {
    Amoeba& cell = *cellPtr;
    if (cell.frozen || !cell.moving()) continue;
    // Touching objects, and for rigid cells how many distinct links touch them.
    std::vector<std::pair<uint32_t, int>> rigidContacts, chainContacts;
    const bool engulfer = cell.isPlayer() || cell.isRival();
    for (b2Body* link : cell.links()) {
      uint32_t lastRigid = 0, lastChain = 0;
      for (b2ContactEdge* e = link->GetContactList(); e; e = e->next) {
        if (!e->contact->IsTouching()) continue;
        const Kind kind = kindOf(e->other);
        const uint32_t id = idOf(e->other);
        if (kind == Kind::Agar || kind == Kind::Bacterium) {
          const Absorbable* a = kind == Kind::Agar ? static_cast<const Absorbable*>(pop.agarById(id)) : pop.bacterium(id);
          if (!a || a->stage != Stage::Free || !towardIt(cell, e->other->GetPosition(), rules_.towardAngle)) continue;
          auto it = std::find_if(candidates_.begin(), candidates_.end(),
                                 [&](const Candidate& c) { return c.cell == cell.id() && c.object == id; });
          if (it == candidates_.end()) candidates_.push_back({cell.id(), id, kind, 0, true});
          else if (!it->seen) it->seen = true, it->held += dt_;
        } else if (kind == Kind::RigidCell && id != lastRigid) {
          lastRigid = id;
          auto it = std::find_if(rigidContacts.begin(), rigidContacts.end(), [&](const auto& p) { return p.first == id; });
          if (it == rigidContacts.end()) rigidContacts.push_back({id, 1});
          else it->second++;
        } else if (kind == Kind::Chain && engulfer && id != cell.id() && id != lastChain) {
          lastChain = id;
          auto it = std::find_if(chainContacts.begin(), chainContacts.end(), [&](const auto& p) { return p.first == id; });
          if (it == chainContacts.end()) chainContacts.push_back({id, 1});
          else it->second++;
        }
      }
    }
    for (const auto& touching : rigidContacts) {
      const uint32_t id = touching.first; // a plain name: clang 14 cannot capture structured bindings
      const RigidCell* r = pop.rigidCell(id);
      if (!r || touching.second < rules_.minContacts || !canAbsorb(pop, cell, *r) ||
          !towardIt(cell, r->kernel()->GetPosition(), rules_.towardAngle))
        continue;
      auto it = std::find_if(candidates_.begin(), candidates_.end(),
                             [&](const Candidate& c) { return c.cell == cell.id() && c.object == id; });
      if (it == candidates_.end()) candidates_.push_back({cell.id(), id, Kind::RigidCell, 0, true});
      else it->seen = true, it->held += dt_;
    }
    for (const auto& touching : chainContacts) {
      const uint32_t id = touching.first;
      const Amoeba* prey = pop.amoeba(id);
      if (!prey || touching.second < rules_.minContacts || !canEngulf(pop, cell, *prey) ||
          !towardIt(cell, prey->centroid(), rules_.towardAngle))
        continue;
      auto it = std::find_if(candidates_.begin(), candidates_.end(),
                             [&](const Candidate& c) { return c.cell == cell.id() && c.object == id; });
      if (it == candidates_.end()) candidates_.push_back({cell.id(), id, Kind::Chain, 0, true});
      else it->seen = true, it->held += dt_;
    }
  }
  // A broken condition resets the timer (thesis 3.1.3).
  candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(), [](const Candidate& c) { return !c.seen; }),
                    candidates_.end());
  for (size_t i = 0; i < candidates_.size();) {
    const Candidate c = candidates_[i];
    Amoeba* cell = pop.amoeba(c.cell);
    if (c.held + 1e-6f >= rules_.holdTime && cell) {
      candidates_.erase(candidates_.begin() + long(i));
      start(pop, *cell, c, events);
    } else {
      ++i;
    }
  }
}

void Absorption::start(Population& pop, Amoeba& cell, const Candidate& c, EventList& events) {
  auto openGate = [&](auto& a, ObjectKind kind) {
    a.stage = Stage::Absorbing;
    a.owner = cell.id();
    a.gateLeft = rules_.agarGateTime;
    a.gated.clear();
    for (size_t i = 0; i < cell.links().size(); ++i)
      if (cell.parts()[i] == Part::Front) a.gated.push_back(Amoeba::linkSerial(cell.links()[i]));
    a.gateBorn = cell.nextLinkSerial();
    const b2Vec2 p = a.body()->GetPosition();
    events.push_back({EventType::AbsorptionStarted, a.id(), p.x, p.y, kind, a.area(), cell.id()});
  };
  if (c.kind == Kind::Agar) return openGate(*pop.agarById(c.object), ObjectKind::Agar);
  if (c.kind == Kind::Bacterium) return openGate(*pop.bacterium(c.object), ObjectKind::Bacterium);
  if (c.kind == Kind::Chain) return startEngulf(pop, cell, c.object, events);
  RigidCell* r = pop.rigidCell(c.object);
  if (!r || !canAbsorb(pop, cell, *r)) return; // another rigid cell started first this step
  r->stage = Stage::Absorbing;
  r->owner = cell.id();
  cell.frozen = true;
  const float target = std::sqrt(rules_.fit * cell.area() / r->area());
  swallows_.push_back({cell.id(), r->id(), 0, std::fmin(1.0f, target)});
  const b2Vec2 p = r->kernel()->GetPosition();
  events.push_back({EventType::AbsorptionStarted, r->id(), p.x, p.y, ObjectKind::RigidCell, r->area(), cell.id()});
}

void Absorption::settleAgar(Population& pop, EventList& events) {
  for (auto& a : pop.agar) settleGate(pop, *a, ObjectKind::Agar, events);
  for (auto& b : pop.bacteria) settleGate(pop, *b, ObjectKind::Bacterium, events);
}

template <typename Pellet>
void Absorption::settleGate(Population& pop, Pellet& a, ObjectKind kind, EventList& events) {
  if (a.stage != Stage::Absorbing) return;
  a.gateLeft -= dt_;
  const Amoeba* cell = pop.amoeba(a.owner);
  const b2Vec2 p = a.body()->GetPosition();
  // The gate closes only once the agar is clear of the chain, so it ends wholly inside or
  // wholly outside. One that cannot get in (a crowded cell) is pushed back out until clear.
  // Closing it on an agar still between links would pop it to either side, so there is no
  // deadline; only the links it passes through count, the others hold it on one side.
  if (a.gateLeft > 0) return;
  if (inGate(*cell, a)) {
    a.releasing = a.gateLeft <= -rules_.agarGateTime;
    return;
  }
  // Clear of the gate, the side it is on is the outcome, whichever way it was being moved.
  const bool in = inside(*cell, p);
  a.gated.clear();
  a.releasing = false;
  a.stage = in ? Stage::Absorbed : Stage::Free;
  events.push_back({in ? EventType::Absorbed : EventType::AbsorptionFailed, a.id(), p.x, p.y, kind, a.area(),
                    a.owner});
  if (!in) a.owner = 0;
}

void Absorption::settleRigid(Population& pop, EventList& events) {
  // Every body inside the cell's outline, and every one clear of its chain.
  auto placed = [](const Amoeba& cell, const RigidCell& r, bool& allIn, bool& clear) {
    allIn = clear = true;
    r.forEachBody([&](b2Body* b) {
      allIn = allIn && inside(cell, b->GetPosition());
      clear = clear && !touchesChain(cell, b->GetPosition(), r.satelliteRadius());
    });
  };
  for (auto& r : pop.rigidCells) {
    const Amoeba* cell = r->crossing && r->stage >= Stage::Absorbed ? pop.amoeba(r->owner) : nullptr;
    bool allIn = false, clear = false;
    if (cell) placed(*cell, *r, allIn, clear);
    r->crossing = cell && !(allIn && clear);
  }
  for (size_t i = 0; i < swallows_.size();) {
    Swallow& s = swallows_[i];
    RigidCell* r = pop.rigidCell(s.rigid);
    Amoeba* cell = pop.amoeba(s.cell);
    s.elapsed += dt_;
    const float t = std::fmin(1.0f, s.elapsed / rules_.rigidTime);
    r->setScale(1 + (s.targetScale - 1) * t);
    if (s.elapsed < rules_.rigidTime) {
      ++i;
      continue;
    }
    bool allIn, clear;
    placed(*cell, *r, allIn, clear);
    const bool timedOut = s.elapsed >= 2 * rules_.rigidTime;
    if (!(allIn && clear) && !timedOut) {
      ++i;
      continue;
    }
    // Timed out with its kernel inside, it is in, and passes the chain until it is clear (crossing).
    const bool in = inside(*cell, r->kernel()->GetPosition()) && (allIn || timedOut);
    r->stage = in ? Stage::Absorbed : Stage::Free;
    r->crossing = in && !(allIn && clear);
    const b2Vec2 p = r->kernel()->GetPosition();
    events.push_back({in ? EventType::Absorbed : EventType::AbsorptionFailed, r->id(), p.x, p.y,
                      ObjectKind::RigidCell, r->area(), cell->id()});
    if (!in) r->owner = 0;
    cell->frozen = false;
    swallows_.erase(swallows_.begin() + long(i));
  }
}

void Absorption::consume(Population& pop, bool playerConsumes, EventList& events) {
  consumingCells_.clear();
  const float rate = dt_ / rules_.consumeTime;
  std::vector<uint32_t> doneAgar, doneRigid, doneBacteria;
  auto step = [&](auto& object, ObjectKind kind, std::vector<uint32_t>& done) {
    if (object.stage != Stage::Absorbed && object.stage != Stage::Consuming) return;
    Amoeba* cell = pop.amoeba(object.owner);
    if (!cell) return;
    // Rivals digest whatever they hold (issue 17), the player's cells while the key is held; an
    // engulfed cell digests nothing.
    if (!digests(*cell, playerConsumes)) {
      object.stage = Stage::Absorbed; // releasing the key pauses consumption
      return;
    }
    object.stage = Stage::Consuming;
    if (!consuming(*cell)) consumingCells_.push_back(cell->id());
    const float scale = object.scale() - rate;
    if (scale > rules_.minScale) {
      object.setScale(scale);
      return;
    }
    const float area = object.area();
    done.push_back(object.id());
    cell->grow(growthFor(kind, area));
    cell->consumedArea += area;
    if (kind == ObjectKind::Agar) cell->consumedAgar++;
    else if (kind == ObjectKind::RigidCell) cell->consumedRigid++;
    const b2Vec2 p = object.position();
    events.push_back({EventType::Consumed, object.id(), p.x, p.y, kind, area, cell->id()});
  };
  for (auto& a : pop.agar) step(*a, ObjectKind::Agar, doneAgar);
  for (auto& r : pop.rigidCells) step(*r, ObjectKind::RigidCell, doneRigid);
  for (auto& b : pop.bacteria) step(*b, ObjectKind::Bacterium, doneBacteria);
  for (uint32_t id : doneAgar) pop.remove(pop.agar, id);
  for (uint32_t id : doneRigid) pop.remove(pop.rigidCells, id);
  for (uint32_t id : doneBacteria) pop.remove(pop.bacteria, id);
  updateFilters(pop); // a rigid cell's kernel being digested passes its digester's particles
  consumeAmoebas(pop, playerConsumes, events);
}

void Absorption::checkImproper(Population& pop, b2World& world, EventList& events) {
  // Thesis 4.2.2: an object inside a cell that did not come through absorption. Only objects
  // whose fixtures overlap the cell's bounds are tested.
  struct Query : b2QueryCallback {
    std::vector<b2Body*> bodies;
    bool ReportFixture(b2Fixture* f) override {
      const Kind k = kindOf(f->GetBody());
      if (k == Kind::Agar || k == Kind::RigidCell || k == Kind::Bacterium) bodies.push_back(f->GetBody());
      return true;
    }
  };
  for (const auto& cellPtr : pop.amoebas) {
    const Amoeba& cell = *cellPtr;
    b2AABB box;
    box.lowerBound = box.upperBound = cell.outline()[0];
    for (const b2Vec2& v : cell.outline()) {
      box.lowerBound = b2Min(box.lowerBound, v);
      box.upperBound = b2Max(box.upperBound, v);
    }
    Query q;
    world.QueryAABB(&q, box);
    for (b2Body* b : q.bodies) {
      if (kindOf(b) == Kind::Agar || kindOf(b) == Kind::Bacterium) {
        const bool agar = kindOf(b) == Kind::Agar;
        Absorbable* a = agar ? static_cast<Absorbable*>(pop.agarById(idOf(b))) : pop.bacterium(idOf(b));
        if (!a || a->stage != Stage::Free) continue;
        const bool in = inside(cell, b->GetPosition());
        if (in && !a->improperlyInside) {
          ++improper_;
          const float area = agar ? pop.agarById(idOf(b))->area() : pop.bacterium(idOf(b))->area();
          events.push_back({EventType::ImproperEntry, idOf(b), b->GetPosition().x, b->GetPosition().y,
                            agar ? ObjectKind::Agar : ObjectKind::Bacterium, area, cell.id()});
        }
        a->improperlyInside = in;
      } else {
        RigidCell* r = pop.rigidCell(idOf(b));
        if (!r || r->stage != Stage::Free || b != r->kernel()) continue;
        const bool in = inside(cell, b->GetPosition());
        if (in && !r->improperlyInside) {
          ++improper_;
          events.push_back({EventType::ImproperEntry, r->id(), b->GetPosition().x, b->GetPosition().y,
                            ObjectKind::RigidCell, r->area(), cell.id()});
        }
        r->improperlyInside = in;
      }
    }
  }
}

} // namespace phago
