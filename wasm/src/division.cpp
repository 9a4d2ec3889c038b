#include "division.h"

#include <algorithm>
#include <cmath>

namespace phago {

size_t Division::indexOf(const Amoeba& cell, const b2Body* link) {
  const auto& links = cell.links();
  return size_t(std::find(links.begin(), links.end(), link) - links.begin());
}

// A pellet (agar or bacterium) in the cell's gate: through or back out within about agarGateTime.
bool Division::passingGate(const Population& pop, const Amoeba& cell) {
  for (const auto& g : pop.agar)
    if (g->owner == cell.id() && g->stage == Stage::Absorbing) return true;
  for (const auto& b : pop.bacteria)
    if (b->owner == cell.id() && b->stage == Stage::Absorbing) return true;
  return false;
}

// Swallowing a rigid cell, engulfing or being engulfed: the cell holds still for seconds.
bool Division::holdingStill(const Population& pop, const Amoeba& cell) {
  if (cell.frozen) return true;
  for (const auto& r : pop.rigidCells)
    if (r->owner == cell.id() && r->stage == Stage::Absorbing) return true;
  return false;
}

// Absorbing objects hold gate and swallow state by cell id: the chain stays as it is until they settle.
bool Division::swallowing(const Population& pop, const Amoeba& cell) {
  return holdingStill(pop, cell) || passingGate(pop, cell);
}

// A swallowed rigid cell is not shrunk below its size once it fits (AbsorptionSpec::fit) and lies
// about the centroid, where the furrow closes: pressed flat there between the closing links, a
// paramecium's kernel left its ring and, digested so, let the cell's particles out (30-minute
// survival soak, high). A cell divides once it has digested what it swallowed.
bool Division::holdsRigidCell(const Population& pop, const Amoeba& cell) {
  for (const auto& r : pop.rigidCells)
    if (r->owner == cell.id() && r->stage != Stage::Free) return true;
  return false;
}

Division::Pull Division::pull(b2World& world, b2Body* a, b2Body* b, float hz) {
  b2DistanceJointDef def;
  def.Initialize(a, b, a->GetPosition(), b->GetPosition());
  def.collideConnected = false; // the two links must meet closer than their circles allow
  // Soft: a rigid joint whose length is moved fights the rope caps and the area constraint, and
  // the links stretch past their caps; a stiff spring, critically damped, yields to them.
  def.frequencyHz = hz;
  def.dampingRatio = 1;
  Pull p{a, b, nullptr, def.length};
  p.joint = static_cast<b2DistanceJoint*>(world.CreateJoint(&def));
  return p;
}

void Division::draw(std::vector<Pull>& pulls, float rest, float t) {
  const float u = std::fmin(1.0f, std::fmax(0.0f, t));
  const float s = u * u * (3 - 2 * u); // eases in and out: no jolt at either end
  for (Pull& p : pulls) p.joint->SetLength(p.from + (rest - p.from) * s);
}

bool Division::closed(const std::vector<Pull>& pulls, size_t count, float reach) {
  for (size_t k = 0; k < count && k < pulls.size(); ++k)
    if ((pulls[k].a->GetPosition() - pulls[k].b->GetPosition()).Length() > reach) return false;
  return pulls.size() >= count;
}

void Division::free(b2World& world, std::vector<Pull>& pulls) {
  for (Pull& p : pulls) world.DestroyJoint(p.joint);
  pulls.clear();
}

uint32_t Division::playerCells(const Population& pop) const {
  uint32_t n = 0;
  for (const auto& a : pop.amoebas) n += a->isPlayer();
  return n;
}

bool Division::slimming(uint32_t cell) const {
  return std::any_of(slims_.begin(), slims_.end(), [cell](const Slim& s) { return s.cell == cell; });
}

bool Division::bigEnough(const Amoeba& cell) const {
  return 0.5f * cell.area() >= rules_.minArea && cell.links().size() >= 24;
}

bool Division::roomInDish(const Population& pop) const {
  return pop.amoebas.size() + furrows_.size() < size_t(rules_.maxAmoebas);
}

bool Division::roomToDivide(const Population& pop, const Amoeba& cell) const {
  if (!cell.isPlayer() || cell.remodelling || slimming(cell.id()) || !bigEnough(cell) || !roomInDish(pop)) return false;
  uint32_t furrowing = 0;
  for (const Furrow& f : furrows_) furrowing += pop.amoeba(f.cell)->isPlayer();
  return playerCells(pop) + furrowing < uint32_t(rules_.maxCells);
}

bool Division::dueToDivide(const Population& pop, const Amoeba& cell, double time) const {
  if (cell.isPlayer() || cell.spec().divideAt <= 0 || cell.area() < cell.spec().divideAt) return false;
  if (cell.stage != Stage::Free || cell.remodelling || slimming(cell.id()) || cell.growing()) return false;
  if (time - cell.dividedAt < rules_.aiInterval) return false;
  return bigEnough(cell) && roomInDish(pop) && !swallowing(pop, cell) && !holdsRigidCell(pop, cell);
}

bool Division::canDivide(const Population& pop, const Amoeba& cell) const {
  return roomToDivide(pop, cell) && !swallowing(pop, cell) && !holdsRigidCell(pop, cell) && !cell.growing();
}

Remodel Division::stage(uint32_t cell) const {
  for (const Furrow& f : furrows_)
    if (f.cell == cell) return Remodel::Dividing;
  for (const Zipper& z : zippers_)
    if (z.cell == cell || z.other == cell) return Remodel::Fusing;
  return Remodel::None;
}

float Division::progress(uint32_t cell) const {
  for (const Furrow& f : furrows_)
    if (f.cell == cell) return std::fmin(1.0f, f.elapsed / rules_.furrowTime);
  for (const Zipper& z : zippers_)
    if (z.cell == cell || z.other == cell) return std::fmin(1.0f, z.elapsed / rules_.fuseTime);
  return 0;
}

float Division::fuseCooldown(const Amoeba& cell, double time) const {
  return float(std::fmax(0.0, rules_.fuseAfter - (time - cell.dividedAt)));
}

void Division::beforeStep(Population& pop, b2World& world, bool splitPressed, b2Vec2 goal, double time) {
  // A split pressed while a pellet passes a cell's gate waits for it to be through: with short
  // gates (holdTime 0.15 s, agarGateTime 0.45 s) a cell eating its way along is nearly always
  // passing one, and a press refused then was lost.
  // So does one still adding the cytoplasm of a meal (at its centroid, where the furrow closes).
  auto waits = [&](const Amoeba& a) {
    return roomToDivide(pop, a) && !holdingStill(pop, a) && (passingGate(pop, a) || a.growing());
  };
  if (splitPressed)
    for (auto& a : pop.amoebas) {
      if (canDivide(pop, *a)) startFurrow(*a, world, goal);
      else if (waits(*a) && std::find(waiting_.begin(), waiting_.end(), a->id()) == waiting_.end())
        waiting_.push_back(a->id());
    }
  for (size_t k = 0; k < waiting_.size();) {
    Amoeba* a = pop.amoeba(waiting_[k]);
    if (a && canDivide(pop, *a)) startFurrow(*a, world, goal);
    else if (a && waits(*a)) {
      ++k;
      continue;
    }
    waiting_.erase(waiting_.begin() + long(k));
  }
  // AI cells divide across their own heading, in list order (deterministic).
  for (auto& a : pop.amoebas)
    if (dueToDivide(pop, *a, time)) startFurrow(*a, world, a->goal());
  for (auto& a : pop.amoebas) a->rideToward.reset();
  for (Furrow& f : furrows_) {
    Amoeba& cell = *pop.amoeba(f.cell);
    growMembrane(f, cell);
    const float end = std::fmax(rules_.furrowTime, f.t0 + 0.2f);
    draw(f.pulls, cell.cortexLength(), (f.drawn - f.t0) / (end - f.t0));
    steerHeld(pop, cell, f);
  }
  for (Zipper& z : zippers_) draw(z.pulls, pop.amoeba(z.cell)->cortexLength(), z.elapsed / rules_.fuseTime);
  // A daughter whose new links could not all be placed (no clear gap) catches up, a link a step.
  for (auto& a : pop.amoebas)
    if (!a->remodelling && a->dividedAt > -1e29) a->growMembrane();
}

void Division::afterStep(Population& pop, b2World& world, uint32_t& nextId, float dt, double time, EventList& events) {
  closeFurrows(pop, world, nextId, dt, time, events);
  closeZippers(pop, world, dt, events);
  slimFused(pop, dt);
  // Ids rise along the list, so the first of a pair is the older cell: the player's own survives.
  for (size_t i = 0; i < pop.amoebas.size(); ++i)
    for (size_t j = i + 1; j < pop.amoebas.size(); ++j)
      if (tryZipper(pop, *pop.amoebas[i], *pop.amoebas[j], world, time)) break;
}

void Division::release(b2World& world, Population& pop) {
  for (Furrow& f : furrows_) {
    f.ends[0] = f.pulls[1].a->GetPosition();
    f.ends[1] = f.pulls[1].b->GetPosition();
    free(world, f.pulls);
    pop.amoeba(f.cell)->unpinch();
  }
  for (Zipper& z : zippers_) {
    free(world, z.pulls);
    pop.amoeba(z.cell)->remodelling = pop.amoeba(z.other)->remodelling = false;
  }
  zippers_.clear();
}

void Division::rebind(Population& pop, b2World& world) {
  // A level change rebuilt the chain at the fused membrane: the drawing in starts again from there.
  for (Slim& s : slims_)
    if (const Amoeba* cell = pop.amoeba(s.cell)) s.from = cell->restLength();
  // The new links nearest where the furrow's ends were carry on from where they are.
  for (Furrow& f : furrows_) {
    Amoeba& cell = *pop.amoeba(f.cell);
    size_t end[2] = {0, 0};
    for (int e = 0; e < 2; ++e)
      for (size_t k = 1; k < cell.outline().size(); ++k)
        if ((cell.outline()[k] - f.ends[e]).LengthSquared() < (cell.outline()[end[e]] - f.ends[e]).LengthSquared()) end[e] = k;
    f.t0 = f.drawn;
    drawFurrow(f, cell, world, end[0], end[1]);
  }
}

} // namespace phago
