// Division's fusion (division.h): the zipper that joins two of the player's cells that touch, and
// the drawing in of the joined chain's second membrane.
#include <algorithm>
#include <cmath>

#include "division.h"

namespace phago {

void Division::closeZippers(Population& pop, b2World& world, float dt, EventList& events) {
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
}

void Division::slimFused(Population& pop, float dt) {
  // A fused cell's links (or those of a cell whose furrow let go) are drawn in at a steady rate
  // (all of it over slimTime), a step at a time while none is stretched past a quarter of its
  // play: the two lobes must round up as the membrane tightens, and a chain drawn in faster than
  // the cytoplasm flows is torn at its caps. Drawn in, it sheds its surplus links. A fused cell
  // engulfed since keeps what it has.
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

} // namespace phago
