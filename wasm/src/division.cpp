#include "division.h"

#include <algorithm>
#include <cmath>

#include "polygon.h"

namespace phago {

namespace {

size_t indexOf(const Amoeba& cell, const b2Body* link) {
  const auto& links = cell.links();
  return size_t(std::find(links.begin(), links.end(), link) - links.begin());
}

// A pellet (agar or bacterium) in the cell's gate: through or back out within about agarGateTime.
bool passingGate(const Population& pop, const Amoeba& cell) {
  for (const auto& g : pop.agar)
    if (g->owner == cell.id() && g->stage == Stage::Absorbing) return true;
  for (const auto& b : pop.bacteria)
    if (b->owner == cell.id() && b->stage == Stage::Absorbing) return true;
  return false;
}

// Swallowing a rigid cell, engulfing or being engulfed: the cell holds still for seconds.
bool holdingStill(const Population& pop, const Amoeba& cell) {
  if (cell.frozen) return true;
  for (const auto& r : pop.rigidCells)
    if (r->owner == cell.id() && r->stage == Stage::Absorbing) return true;
  return false;
}

// Absorbing objects hold gate and swallow state by cell id: the chain stays as it is until they settle.
bool swallowing(const Population& pop, const Amoeba& cell) { return holdingStill(pop, cell) || passingGate(pop, cell); }

// The room a cell holds for the amoebas it has engulfed (absorption.cpp), taken out of (sign -1)
// or put back into (+1) its area target: a divided cell's target is shared by particle share, the
// room goes with the prey.
void holdRooms(Population& pop, Amoeba& cell, float sign) {
  for (const auto& a : pop.amoebas)
    if (a->owner == cell.id() && a->stage >= Stage::Absorbed) cell.holdInside(sign * a->heldByOwner);
}

// Absorbed and consuming objects, engulfed amoebas included, go with the cell whose outline holds them.
void handOverObjects(Population& pop, const Amoeba& from, const Amoeba& to) {
  auto holds = [&](b2Vec2 p) { return pointInPolygon(to.outline().data(), to.outline().size(), p); };
  for (auto& g : pop.agar)
    if (g->owner == from.id() && g->stage >= Stage::Absorbed && holds(g->position())) g->owner = to.id();
  for (auto& r : pop.rigidCells)
    if (r->owner == from.id() && r->stage >= Stage::Absorbed && holds(r->position())) r->owner = to.id();
  for (auto& b : pop.bacteria)
    if (b->owner == from.id() && b->stage >= Stage::Absorbed && holds(b->position())) b->owner = to.id();
  for (auto& a : pop.amoebas)
    if (a->owner == from.id() && a->stage >= Stage::Absorbed && holds(a->centroid())) a->owner = to.id();
}

// The two loops the furrow's closing pull i-j cuts the chain into, as in Amoeba::divide: i..j
// stays, j + 1..i - 1 goes.
void halves(const Amoeba& cell, size_t i, size_t j, std::vector<b2Vec2> out[2]) {
  const auto& links = cell.links();
  const size_t n = links.size();
  for (size_t k = i;; k = (k + 1) % n) {
    out[0].push_back(links[k]->GetPosition());
    if (k == j) break;
  }
  for (size_t k = (j + 1) % n; k != i; k = (k + 1) % n) out[1].push_back(links[k]->GetPosition());
}

// A chord i-j that cuts the outline into two simple loops with 30-70 % of the area each.
bool fairCut(const std::vector<b2Vec2>& o, size_t i, size_t j) {
  const auto halves = chordLoops(o, i, j);
  float area[2];
  for (int h = 0; h < 2; ++h) {
    if (halves[h].size() < 8 || !isSimplePolygon(halves[h].data(), halves[h].size())) return false;
    area[h] = polygonArea(halves[h].data(), halves[h].size());
    if (area[h] <= 0) return false;
  }
  const float share = area[0] / (area[0] + area[1]);
  return share >= 0.3f && share <= 0.7f;
}

} // namespace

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
  return bigEnough(cell) && roomInDish(pop) && !swallowing(pop, cell);
}

bool Division::canDivide(const Population& pop, const Amoeba& cell) const {
  return roomToDivide(pop, cell) && !swallowing(pop, cell) && !cell.growing();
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

bool Division::startFurrow(Amoeba& cell, b2World& world, b2Vec2 goal) {
  b2Vec2 heading = goal - cell.centroid();
  if (heading.Normalize() < 1e-3f) heading.Set(1, 0);
  Furrow f{cell.id(), b2Vec2(-heading.y, heading.x), 0, 0, 0, {}, {0, 0}, {}, {}};
  // The ends are the links farthest out along the furrow on either side, or else the link
  // opposite the first; a chord that does not cut the cell fairly in two divides nothing.
  const std::vector<b2Vec2>& o = cell.outline();
  const size_t n = o.size();
  size_t i = 0, j = 0;
  for (size_t k = 1; k < n; ++k) {
    if (b2Dot(o[k] - cell.centroid(), f.across) > b2Dot(o[i] - cell.centroid(), f.across)) i = k;
    if (b2Dot(o[k] - cell.centroid(), f.across) < b2Dot(o[j] - cell.centroid(), f.across)) j = k;
  }
  if (!fairCut(o, i, j)) j = (i + n / 2) % n;
  if (!fairCut(o, i, j)) return false;
  cell.setMembrane(std::sqrt(2.0));
  drawFurrow(f, cell, world, i, j);
  furrows_.push_back(std::move(f));
  return true;
}

void Division::drawFurrow(Furrow& f, Amoeba& cell, b2World& world, size_t i, size_t j) {
  const size_t n = cell.links().size();
  f.pulls.push_back(pull(world, cell.links()[(i + n - 1) % n], cell.links()[(j + 1) % n], rules_.pullHz));
  f.pulls.push_back(pull(world, cell.links()[i], cell.links()[j], rules_.pullHz));
  planMembrane(cell, f, i, j);
  cell.pinch(i, j);
  cell.remodelling = true;
}

void Division::planMembrane(const Amoeba& cell, Furrow& f, size_t i, size_t j) {
  // Each side grows toward what the growth law gives a cell of its share of the area (the chord
  // i-j cuts the outline in two).
  const double share = chordShare(cell.outline(), i, j);
  f.want[0] = cell.linkTargetForShare(share) + 1;
  f.want[1] = cell.linkTargetForShare(1 - share) + 1;
}

void Division::growMembrane(Furrow& f, Amoeba& cell) {
  // One new link a step, on the side furthest short of its links, in its widest gap that is clear
  // (Amoeba::insertLinkAt), not beside the waist, whose links must stay face to face. A planned
  // gap that was not clear (a platelet pressed on the cell) lost its link: a lobe left short of
  // membrane was stretched past its caps as the furrow closed. Gaps beside a link this furrow
  // inserted go last, so new links do not crowd (and fold over) one another.
  const size_t n = cell.links().size();
  const size_t i = indexOf(cell, f.pulls[1].a), j = indexOf(cell, f.pulls[1].b);
  const int count[2] = {int((j + n - i) % n + 1), int((i + n - j) % n) - 1};
  // Side 0 may grow in the gaps i+1..j-2, side 1 in j+1..i-2 (gap k lies between links k and k+1).
  const size_t from[2] = {(i + 1) % n, (j + 1) % n};
  const int gaps[2] = {count[0] - 3, count[1] - 1};
  const int first = f.want[0] - count[0] >= f.want[1] - count[1] ? 0 : 1;
  for (int s : {first, 1 - first}) {
    if (count[s] >= f.want[s]) continue;
    std::vector<std::pair<float, size_t>> order;
    for (int g = 0; g < gaps[s]; ++g) {
      const size_t k = (from[s] + size_t(g)) % n;
      const b2Body* a = cell.links()[k];
      const b2Body* b = cell.links()[(k + 1) % n];
      const bool crowded = std::find(f.born.begin(), f.born.end(), a) != f.born.end() ||
                           std::find(f.born.begin(), f.born.end(), b) != f.born.end();
      order.push_back({(crowded ? 0.0f : 1e6f) + (b->GetPosition() - a->GetPosition()).Length(), k});
    }
    std::sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first || (x.first == y.first && x.second < y.second); });
    for (const auto& gap : order)
      if (cell.insertLinkAt(gap.second)) {
        f.born.push_back(cell.links()[(gap.second + 1) % cell.links().size()]);
        return;
      }
  }
}

void Division::steerHeld(Population& pop, const Amoeba& cell, const Furrow& f) {
  // An engulfed amoeba rides toward the centre of the daughter-to-be it is in (or the nearer one),
  // not the mother's centroid, where the furrow closes: pressed flat there between the closing
  // links, its soft cortex let its cytoplasm out. handOverObjects gives it to that daughter.
  std::vector<b2Vec2> loop[2];
  halves(cell, indexOf(cell, f.pulls[1].a), indexOf(cell, f.pulls[1].b), loop);
  if (loop[0].size() < 3 || loop[1].size() < 3) return;
  const b2Vec2 centre[2] = {polygonCentroid(loop[0].data(), loop[0].size()), polygonCentroid(loop[1].data(), loop[1].size())};
  for (auto& a : pop.amoebas) {
    if (a->owner != cell.id() || a->stage < Stage::Absorbed) continue;
    const b2Vec2 p = a->centroid();
    const bool in[2] = {pointInPolygon(loop[0].data(), loop[0].size(), p), pointInPolygon(loop[1].data(), loop[1].size(), p)};
    const int side = in[0] != in[1] ? int(in[1]) : int((p - centre[1]).LengthSquared() < (p - centre[0]).LengthSquared());
    a->rideToward = centre[side];
  }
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
  // A furrow or zipper that has not closed this long after its schedule gives up rather than
  // cut a chain across a gap its links cannot span.
  constexpr float kGrace = 0.6f;
  // The pulls draw toward the cortex's length, inside the rope's (the rest length): the joint
  // that closes each loop must not be born much longer than its rope, which would snap its links
  // together (and a particle out past them). But two rungs of links cannot come closer than
  // their circles allow across the diagonal: with links spaced at the rest length s and of radius
  // r, sqrt(4 r^2 - s^2), past the rest length at ultra's fine spacing.
  auto closingReach = [](const Amoeba& cell) {
    const float r = cell.linkRadius(), s = cell.restLength();
    return std::fmax(s, 1.02f * std::sqrt(std::fmax(0.0f, 4 * r * r - s * s)));
  };
  for (size_t k = 0; k < furrows_.size();) {
    Furrow& f = furrows_[k];
    f.elapsed += dt;
    Amoeba& cell = *pop.amoeba(f.cell);
    // The pulls are drawn in only while the membrane has play: a lobe whose new links have not
    // found a clear gap yet waits for them rather than be stretched past its caps. A furrow not
    // closed two furrow times and the grace after it began lets go.
    if (cell.maxStretch() < 1 + 0.5f * (cell.spec().chain.maxStretch - 1)) f.drawn += dt;
    const float end = std::fmax(rules_.furrowTime, f.t0 + 0.2f);
    const bool done = f.drawn >= end && closed(f.pulls, 2, closingReach(cell));
    if (!done && f.elapsed < 2 * rules_.furrowTime + kGrace) {
      ++k;
      continue;
    }
    cell.remodelling = false;
    const size_t i = indexOf(cell, f.pulls[1].a), j = indexOf(cell, f.pulls[1].b);
    const b2Vec2 seam = 0.5f * (f.pulls[1].a->GetPosition() + f.pulls[1].b->GetPosition());
    free(world, f.pulls);
    furrows_.erase(furrows_.begin() + long(k));
    if (!done) {
      cell.unpinch();
      continue;
    }
    holdRooms(pop, cell, -1);
    std::unique_ptr<Amoeba> d = cell.divide(i, j, nextId++);
    cell.dividedAt = d->dividedAt = time;
    handOverObjects(pop, cell, *d);
    holdRooms(pop, cell, 1);
    holdRooms(pop, *d, 1);
    events.push_back({EventType::Divided, d->id(), seam.x, seam.y, ObjectKind::Amoeba, d->area(), cell.id()});
    pop.amoebas.push_back(std::move(d));
  }

  for (size_t k = 0; k < zippers_.size();) {
    Zipper& z = zippers_[k];
    z.elapsed += dt;
    Amoeba& a = *pop.amoeba(z.cell);
    Amoeba& b = *pop.amoeba(z.other);
    const float reach = 0.97f * a.restLength() * a.spec().chain.maxStretch;
    const bool done = z.elapsed >= 0.5f * rules_.fuseTime && closed(z.pulls, 2, reach);
    if (!done && z.elapsed < rules_.fuseTime + kGrace) {
      ++k;
      continue;
    }
    a.remodelling = b.remodelling = false;
    const size_t ia = indexOf(a, z.pulls[0].a), ib = indexOf(b, z.pulls[0].b);
    const b2Vec2 seam = 0.5f * (z.pulls[0].a->GetPosition() + z.pulls[0].b->GetPosition());
    free(world, z.pulls);
    const uint32_t gone = b.id();
    zippers_.erase(zippers_.begin() + long(k));
    if (!done) continue;
    const float area = b.area();
    a.fuse(b, ia, ib);
    slims_.push_back({a.id(), a.restLength()});
    a.remodelling = true; // holds still while its membrane is drawn in: crawling would stretch the links
    for (auto& g : pop.agar)
      if (g->owner == gone) g->owner = a.id();
    for (auto& r : pop.rigidCells)
      if (r->owner == gone) r->owner = a.id();
    for (auto& g : pop.bacteria)
      if (g->owner == gone) g->owner = a.id();
    for (auto& m : pop.amoebas)
      if (m->owner == gone) m->owner = a.id();
    events.push_back({EventType::Fused, gone, seam.x, seam.y, ObjectKind::Amoeba, area, a.id()});
    pop.remove(pop.amoebas, gone);
  }

  // A fused cell's links are drawn in at a steady rate (all of it over slimTime), a step at a time
  // while none is stretched past a quarter of its play: the two lobes must round up as the
  // membrane tightens, and a chain drawn in faster than the cytoplasm flows is torn at its caps.
  // Drawn in, it sheds its surplus links. A fused cell engulfed since keeps what it has.
  for (size_t k = 0; k < slims_.size();) {
    Slim& s = slims_[k];
    Amoeba* cell = pop.amoeba(s.cell);
    const float target = cell ? cell->slimRestLength() : 0;
    if (cell && cell->stage == Stage::Free && cell->restLength() > target) {
      const float room = 1 + 0.25f * (cell->spec().chain.maxStretch - 1);
      if (cell->maxStretch() < room)
        cell->setRestLength(std::fmax(target, cell->restLength() - (s.from - target) * dt / rules_.slimTime));
      ++k;
      continue;
    }
    if (cell && cell->stage == Stage::Free) cell->settleMembrane();
    if (cell) cell->remodelling = false;
    slims_.erase(slims_.begin() + long(k));
  }

  // Ids rise along the list, so the first of a pair is the older cell: the player's own survives.
  for (size_t i = 0; i < pop.amoebas.size(); ++i)
    for (size_t j = i + 1; j < pop.amoebas.size(); ++j)
      if (tryZipper(pop, *pop.amoebas[i], *pop.amoebas[j], world, time)) break;
}

bool Division::tryZipper(Population& pop, Amoeba& a, Amoeba& b, b2World& world, double time) {
  for (const Amoeba* c : {&a, &b})
    if (!c->isPlayer() || c->remodelling || slimming(c->id()) || swallowing(pop, *c) || fuseCooldown(*c, time) > 0)
      return false;
  const std::vector<b2Vec2>& oa = a.outline();
  const std::vector<b2Vec2>& ob = b.outline();
  const float touch = 2.25f * a.spec().chain.linkRadius;
  b2AABB ba, bb;
  ba.lowerBound = ba.upperBound = oa[0];
  bb.lowerBound = bb.upperBound = ob[0];
  for (const b2Vec2& v : oa) ba.lowerBound = b2Min(ba.lowerBound, v), ba.upperBound = b2Max(ba.upperBound, v);
  for (const b2Vec2& v : ob) bb.lowerBound = b2Min(bb.lowerBound, v), bb.upperBound = b2Max(bb.upperBound, v);
  if (ba.lowerBound.x > bb.upperBound.x + touch || bb.lowerBound.x > ba.upperBound.x + touch ||
      ba.lowerBound.y > bb.upperBound.y + touch || bb.lowerBound.y > ba.upperBound.y + touch)
    return false;
  // Facing counter-clockwise chains run opposite ways where they touch: link a + 1 faces b - 1.
  const size_t n = oa.size(), m = ob.size();
  size_t bestA = 0, bestB = 0;
  float best = touch;
  for (size_t k = 0; k < n; ++k)
    for (size_t l = 0; l < m; ++l) {
      const float d0 = (oa[k] - ob[l]).Length();
      if (d0 >= best) continue;
      const float d1 = (oa[(k + 1) % n] - ob[(l + m - 1) % m]).Length();
      if (std::fmax(d0, d1) < best) best = std::fmax(d0, d1), bestA = k, bestB = l;
    }
  if (best >= touch) return false;
  Zipper z{a.id(), b.id(), 0, {}};
  z.pulls.push_back(pull(world, a.links()[bestA], b.links()[bestB], rules_.pullHz));
  z.pulls.push_back(pull(world, a.links()[(bestA + 1) % n], b.links()[(bestB + m - 1) % m], rules_.pullHz));
  a.remodelling = b.remodelling = true;
  zippers_.push_back(std::move(z));
  return true;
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
