#include "absorption.h"

#include <algorithm>
#include <cmath>

#include "cell_geometry.h"
#include "room_climb.h"

// Issue 17: amoebas engulfing amoebas (the player or rivals), Absorption's part that takes in a
// whole cell: who can engulf whom, the start, the pull, the room held, the outcome, digestion.

namespace phago {

namespace {

// A digested amoeba is gone at this scale at the latest: smaller, the captor's particles (its own
// size) and Box2D's absolute slop force its links apart past their caps (survival soak).
constexpr float kLeastAmoebaScale = 0.35f;

// The room `prey` takes inside its owner: `share` of its outline's area (it rises as the prey is
// pulled in, so the owner's chain is not stretched at once, and follows the prey as it shrinks).
void holdRoom(Population& pop, Amoeba& prey, float share) {
  Amoeba* owner = pop.amoeba(prey.owner);
  const float room = share * std::fabs(polygonArea(prey.outline().data(), prey.outline().size()));
  if (owner) owner->holdInside(room - prey.heldByOwner);
  prey.heldByOwner = room;
}

// The prey and what it holds shrink together, each held object about its own centre: kept at its
// size, a paramecium a daughter of the player had swallowed filled the daughter as it was digested,
// and the daughter's links were forced past their caps around it (30-minute survival soak).
void scaleWithContents(Population& pop, Amoeba& prey, float scale) {
  const float ratio = scale / prey.scale();
  prey.setScale(scale);
  auto shrink = [&](auto& o) {
    if (o.owner == prey.id() && o.stage >= Stage::Absorbed) o.setScale(o.scale() * ratio);
  };
  for (auto& a : pop.agar) shrink(*a);
  for (auto& r : pop.rigidCells) shrink(*r);
  for (auto& b : pop.bacteria) shrink(*b);
  for (auto& a : pop.amoebas) {
    if (a->owner != prey.id() || a->stage < Stage::Absorbed) continue;
    a->heldByOwner *= ratio * ratio; // the prey's setScale scaled the room it holds for it
    scaleWithContents(pop, *a, a->scale() * ratio);
    holdRoom(pop, *a, 1);
  }
}

// Where an engulfed amoeba is taken inside `cell`: its centroid if the prey fits there with a
// link's width to spare; else up the room about the prey (how far a point is from the chain, less
// outside it) until it fits, or to the most room near it. Pulled into a cell in two lobes, whose
// centroid lay in the waist pinched between two red cells, the prey pressed the captor's
// cytoplasm against its own chain there and a particle was squeezed out across it (30-minute
// survival soak, low); climbing the room, it never passes a waist.
b2Vec2 roomFor(const Amoeba& cell, const Amoeba& prey) {
  const b2Vec2 from = prey.centroid();
  float reach = 0; // the prey's outline from its centre, at its farthest
  for (const b2Vec2& v : prey.outline()) reach = std::fmax(reach, (v - from).Length());
  const float need = reach + prey.linkRadius() + 2 * cell.linkRadius();
  auto room = [&](b2Vec2 p) {
    float least = b2_maxFloat;
    for (const b2Vec2& v : cell.outline()) least = std::fmin(least, (v - p).LengthSquared());
    return (inside(cell, p) ? 1.0f : -1.0f) * std::sqrt(least) - cell.linkRadius();
  };
  if (room(cell.centroid()) >= need) return cell.centroid();
  return climbToRoom(from, need, std::fmax(0.25f * reach, cell.linkRadius()), room);
}

} // namespace

bool Absorption::canEngulf(const Population& pop, const Amoeba& cell, const Amoeba& prey) const {
  if (&cell == &prey || cell.stage != Stage::Free || prey.stage != Stage::Free || cell.frozen || prey.frozen) return false;
  // Neither side while its chain is cut or joined (a furrow, a fusion): a daughter born of a cell
  // being pulled in came free across its captor's chain, links past their caps (survival soak).
  if (cell.remodelling || prey.remodelling) return false;
  if (!(cell.isPlayer() || cell.isRival()) || !(prey.isPlayer() || prey.isRival())) return false;
  // The player's own cells (a divided cell's daughters) fuse with one another (division.h); they never engulf.
  if (cell.isPlayer() && prey.isPlayer()) return false;
  if (!bigEnough(cell, prey)) return false;
  // One amoeba at a time: a second pulled toward the centroid where the first rides pressed into
  // it, failed, started again, and its cytoplasm was squeezed out between the two (survival soak).
  for (const auto& a : pop.amoebas)
    if (a->owner == cell.id() && a->stage != Stage::Free) return false;
  // A prey with an agar in its gate would leave it half across its chain.
  for (const auto& a : pop.agar)
    if (a->owner == prey.id() && a->stage == Stage::Absorbing) return false;
  return true;
}

uint32_t Absorption::engulfing(const Amoeba& cell) const {
  for (const Engulf& e : engulfs_)
    if (e.cell == cell.id()) return e.prey;
  return 0;
}

void Absorption::startEngulf(Population& pop, Amoeba& cell, uint32_t preyId, EventList& events) {
  Amoeba* prey = pop.amoeba(preyId);
  if (!prey || !canEngulf(pop, cell, *prey)) return; // it started something else this step
  prey->stage = Stage::Absorbing;
  prey->owner = cell.id();
  prey->frozen = cell.frozen = true;
  prey->setParticleFilter(true);
  const float target = std::sqrt(rules_.fit * cell.area() / prey->area());
  engulfs_.push_back({cell.id(), prey->id(), 0, prey->scale(), prey->scale() * std::fmin(1.0f, target)});
  const b2Vec2 p = prey->centroid();
  events.push_back({EventType::EngulfingStarted, prey->id(), p.x, p.y, ObjectKind::Amoeba, prey->area(), cell.id()});
}

void Absorption::pullEngulfed(Population& pop) {
  // An engulfed amoeba is pulled in as a whole, chain and cytoplasm, as a rigid cell is, toward
  // its captor's centroid or, if it does not fit there, the nearest place it fits.
  for (const Engulf& e : engulfs_) {
    Amoeba* prey = pop.amoeba(e.prey);
    const Amoeba* cell = pop.amoeba(e.cell);
    const float left = std::fmax(rules_.rigidTime - e.elapsed, 0.25f * rules_.rigidTime);
    b2Vec2 d = roomFor(*cell, *prey) - prey->centroid();
    const float distance = d.Normalize();
    prey->pull(std::fmin(std::fmax(distance / left, 1.0f), distance * rules_.rigidPullRate) * d);
  }
  // An amoeba held inside another rides along with it, toward its centroid (roomFor).
  for (auto& prey : pop.amoebas) {
    if (prey->stage < Stage::Absorbed) continue;
    const Amoeba* cell = pop.amoeba(prey->owner);
    if (!cell) continue;
    b2Vec2 d = (prey->rideToward ? *prey->rideToward : roomFor(*cell, *prey)) - prey->centroid();
    const float distance = d.Normalize();
    // No faster than the cell crawls: pressed harder, it stretches its captor's chain from inside.
    prey->pull(std::fmin(distance * rules_.rigidPullRate, cell->spec().speed) * d);
  }
}

bool Absorption::ShouldCollide(b2Fixture* fixture, b2ParticleSystem* particles, int32) {
  const b2Body* b = fixture->GetBody();
  if (!pop_) return true;
  if (kindOf(b) == Kind::RigidCell) {
    // A rigid cell being digested is smaller than its digester's particles near the end: pressed
    // by them its kernel left its ring. Its ring still holds them off; its own joints hold the kernel.
    const RigidCell* r = pop_->rigidCell(idOf(b));
    if (!r || r->stage != Stage::Consuming || b != r->kernel()) return true;
    const Amoeba* cell = pop_->amoeba(r->owner);
    return !(cell && &cell->particles() == particles);
  }
  if (kindOf(b) == Kind::Platelet) {
    // An amoeba being engulfed passes over red cells, as cells in a film pass above one another:
    // pulled at several times its crawl against an anchored red cell, its chain and cytoplasm
    // were caught between the two and a particle was squeezed out (survival soak, low). So does
    // one taken in still across its captor's chain: a red cell it lay over when the pull ended,
    // felt again, held its outer links while it was digested, and they were forced past their
    // caps (survival soak, medium).
    for (const auto& a : pop_->amoebas)
      if (&a->particles() == particles) return a->stage != Stage::Absorbing && !a->crossing;
    return true;
  }
  if (kindOf(b) != Kind::Chain) return true;
  const Amoeba* chain = pop_->amoeba(idOf(b));
  for (const auto& a : pop_->amoebas) {
    if (&a->particles() != particles) continue;
    // An engulfed cell's cytoplasm passes its captor's links; a captor's cytoplasm flows through
    // the cell it holds (it is being dissolved: pressed by the captor's larger particles its
    // small links would be forced apart).
    if (a->stage != Stage::Free && a->owner == idOf(b)) return false;
    return !(chain && chain->owner == a->id() && chain->stage >= Stage::Absorbed);
  }
  return true;
}

void Absorption::updateFilters(Population& pop) {
  for (auto& a : pop.amoebas) {
    bool holds = false;
    for (const auto& b : pop.amoebas) holds = holds || (b->owner == a->id() && b->stage >= Stage::Absorbed);
    for (const auto& r : pop.rigidCells) holds = holds || (r->owner == a->id() && r->stage == Stage::Consuming);
    a->setParticleFilter(a->stage != Stage::Free || holds);
  }
}

void Absorption::settleEngulf(Population& pop, EventList& events) {
  for (auto& prey : pop.amoebas) {
    const Amoeba* cell = prey->crossing ? pop.amoeba(prey->owner) : nullptr;
    if (!cell) {
      prey->crossing = false;
      continue;
    }
    bool clear = true;
    for (const b2Vec2& v : prey->outline()) clear = clear && inside(*cell, v) && !touchesChain(*cell, v, prey->linkRadius());
    prey->crossing = !clear;
  }
  for (size_t i = 0; i < releases_.size();) {
    Release& r = releases_[i];
    Amoeba* cell = pop.amoeba(r.cell);
    const float step = std::fmin(r.left, r.room * dt_ / rules_.rigidTime);
    if (cell) cell->holdInside(-step);
    r.left -= step;
    if (cell && r.left > 0) ++i;
    else releases_.erase(releases_.begin() + long(i));
  }
  for (size_t i = 0; i < engulfs_.size();) {
    Engulf& e = engulfs_[i];
    Amoeba* prey = pop.amoeba(e.prey);
    Amoeba* cell = pop.amoeba(e.cell);
    e.elapsed += dt_;
    const float t = std::fmin(1.0f, e.elapsed / rules_.rigidTime);
    scaleWithContents(pop, *prey, e.fromScale + (e.toScale - e.fromScale) * t);
    holdRoom(pop, *prey, t);
    if (e.elapsed < rules_.rigidTime) {
      ++i;
      continue;
    }
    bool allIn = true, clear = true;
    for (const b2Vec2& v : prey->outline()) {
      allIn = allIn && inside(*cell, v);
      clear = clear && !touchesChain(*cell, v, prey->linkRadius());
    }
    const bool timedOut = e.elapsed >= 2 * rules_.rigidTime;
    if (!(allIn && clear) && !timedOut) {
      ++i;
      continue;
    }
    // Timed out with its centre inside, it is in: released there, a free cell inside its captor
    // pressed the captor's chain past its caps from within (survival soak).
    const bool in = inside(*cell, prey->centroid()) && (allIn || timedOut);
    const b2Vec2 p = prey->centroid();
    events.push_back({in ? EventType::Engulfed : EventType::EngulfingFailed, prey->id(), p.x, p.y, ObjectKind::Amoeba,
                      prey->area() / (prey->scale() * prey->scale()), cell->id()});
    if (in) {
      prey->stage = Stage::Absorbed;
      prey->crossing = !(allIn && clear);
    } else {
      // The room is given back over the pull's time: dropped at once, the area target falls by
      // the prey's size in a step and the chain snaps in past its caps (survival soak).
      releases_.push_back({cell->id(), prey->heldByOwner, prey->heldByOwner});
      prey->heldByOwner = 0;
      prey->stage = Stage::Free;
      prey->owner = 0;
      prey->frozen = false;
      prey->setParticleFilter(false);
    }
    cell->frozen = false;
    engulfs_.erase(engulfs_.begin() + long(i));
    updateFilters(pop);
  }
}

void Absorption::digest(Population& pop, Amoeba& cell, Amoeba& prey, EventList& events) {
  // What the prey held is inside the cell now: it becomes the cell's.
  const uint32_t from = prey.id();
  auto adopt = [&](Absorbable& o) {
    if (o.owner != from || o.stage < Stage::Absorbed) return;
    o.owner = cell.id();
    o.stage = Stage::Absorbed;
  };
  for (auto& a : pop.agar) adopt(*a);
  for (auto& r : pop.rigidCells) adopt(*r);
  for (auto& b : pop.bacteria) adopt(*b);
  for (auto& a : pop.amoebas) {
    if (a->owner != from || a->stage < Stage::Absorbed) continue;
    a->heldByOwner = 0; // the prey held its room; the cell holds it now
    adopt(*a);
    holdRoom(pop, *a, 1);
  }
  holdRoom(pop, prey, 0);
  const float area = prey.area() / (prey.scale() * prey.scale());
  cell.grow(rules_.growth * area);
  cell.consumedArea += area;
  const b2Vec2 p = prey.centroid();
  events.push_back({EventType::Consumed, from, p.x, p.y, ObjectKind::Amoeba, area, cell.id()});
  candidates_.erase(std::remove_if(candidates_.begin(), candidates_.end(),
                                   [&](const Candidate& c) { return c.cell == from || c.object == from; }),
                    candidates_.end());
  pop.remove(pop.amoebas, from);
  updateFilters(pop);
}

void Absorption::consumeAmoebas(Population& pop, bool playerConsumes, EventList& events) {
  const float rate = dt_ / rules_.consumeTime;
  // Engulfed rivals shrink the same way. The player's first cell is never digested (its round is
  // over); a daughter engulfed is the cell the player lost, digested as a rival is. Kept whole, it
  // held its captor for good: a cell engulfs one amoeba at a time.
  const auto first = std::find_if(pop.amoebas.begin(), pop.amoebas.end(), [](const auto& a) { return a->isPlayer(); });
  const uint32_t playerFirst = first == pop.amoebas.end() ? 0 : (*first)->id();
  std::vector<uint32_t> doneAmoebas;
  for (auto& prey : pop.amoebas) {
    if (prey->stage < Stage::Absorbed || prey->id() == playerFirst) continue;
    Amoeba* cell = pop.amoeba(prey->owner);
    if (!cell || !digests(*cell, playerConsumes)) {
      prey->stage = Stage::Absorbed;
      continue;
    }
    prey->stage = Stage::Consuming;
    if (!consuming(*cell)) consumingCells_.push_back(cell->id());
    const float scale = prey->scale() - rate;
    if (scale > std::fmax(rules_.minScale, kLeastAmoebaScale)) {
      scaleWithContents(pop, *prey, scale);
      holdRoom(pop, *prey, 1);
    } else {
      doneAmoebas.push_back(prey->id());
    }
  }
  for (uint32_t id : doneAmoebas) {
    Amoeba* prey = pop.amoeba(id);
    if (prey) digest(pop, *pop.amoeba(prey->owner), *prey, events);
  }
}

} // namespace phago
