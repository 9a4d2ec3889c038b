// Division's furrow (division.h): where it runs, the pulls that close it, the membrane each side
// grows meanwhile, and the cut into two cells when it has closed.
#include <algorithm>
#include <cmath>

#include "division.h"
#include "polygon.h"

namespace phago {

namespace {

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

void Division::closeFurrows(Population& pop, b2World& world, uint32_t& nextId, float dt, double time, EventList& events) {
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
      // Let go, the cell still has the membrane it grew for two daughters (sqrt 2 times its
      // growth law's): it draws it in and sheds the surplus links as a fused cell does. Kept, the
      // slack chain of a cell that then grew let particles out (30-minute survival soak, high).
      cell.unpinch();
      slims_.push_back({cell.id(), cell.restLength()});
      cell.remodelling = true;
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
}

} // namespace phago
