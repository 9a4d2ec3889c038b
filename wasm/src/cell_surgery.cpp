// Chain surgery of division and fusion (division.h decides when): cutting one chain into two
// loops, joining two into one, and handing links, particles and the area target over. Nothing is
// created or destroyed.
#include <algorithm>
#include <cmath>

#include "amoeba.h"
#include "polygon.h"

namespace phago {

Amoeba::Amoeba(Amoeba& parent, uint32_t id)
    : spec_(parent.spec_), id_(id), world_(parent.world_), rng_(parent.rng_.next64()), timeStep_(parent.timeStep_),
      linearDamping_(parent.linearDamping_), particleIds_(parent.particleIds_) {
  initialLinks_ = parent.initialLinks_;
  initialParticles_ = parent.initialParticles_;
  initialRestLength_ = parent.initialRestLength_;
  linkScale_ = parent.linkScale_;
  particleScale_ = parent.particleScale_;
  scale_ = parent.scale_;
  particleFlags_ = parent.particleFlags_; // the particles it is handed keep the engulfing filter
  meals_ = parent.meals_;
  restLength_ = parent.restLength_;
  goal_ = parent.goal_;
  dividedAt = parent.dividedAt;
  particles_ = createParticles(parent.particles_->GetRadius());
}

void Amoeba::adopt(b2Body* link) {
  // A serial of this cell's own: agar gates compare serials within one cell.
  link->GetFixtureList()->SetUserData(reinterpret_cast<void*>(uintptr_t(nextLinkSerial_++)));
  tag(link, Kind::Chain, id_);
  links_.push_back(link);
}

template <typename Give>
int32_t Amoeba::handOver(Amoeba& to, Give give) {
  // A new system for what stays, as in rebuildParticles: LiquidFun destroys particles lazily.
  const int32 count = particles_->GetParticleCount();
  void* const* user = particles_->GetUserDataBuffer();
  std::vector<b2ParticleDef> keep;
  int32_t given = 0;
  for (int32 i = 0; i < count; ++i) {
    b2ParticleDef def = particleDef(i);
    if (give(i)) {
      def.flags = b2_waterParticle | b2_viscousParticle | to.particleFlags_;
      def.userData = to.adoptTag(particleTag(i));
      freeTags_.push_back(uint32_t(reinterpret_cast<uintptr_t>(user[i])));
      to.particles_->CreateParticle(def);
      ++given;
    } else {
      keep.push_back(def);
    }
  }
  if (given == 0) return 0;
  const float radius = particles_->GetRadius();
  world_.DestroyParticleSystem(particles_);
  particles_ = createParticles(radius);
  for (const b2ParticleDef& p : keep) particles_->CreateParticle(p);
  return given;
}

std::unique_ptr<Amoeba> Amoeba::divide(size_t i, size_t j, uint32_t id) {
  settleUnfolding(); // its rope spans two links: it would join the daughters
  const size_t n = links_.size();
  std::vector<b2Body*> keep, give;
  for (size_t k = i;; k = (k + 1) % n) {
    keep.push_back(links_[k]);
    if (k == j) break;
  }
  for (size_t k = (j + 1) % n; k != i; k = (k + 1) % n) give.push_back(links_[k]);
  b2Body* before = links_[(i + n - 1) % n];
  b2Body* after = links_[(j + 1) % n];
  if (area_) area_->detach();
  unjoin(links_[j], after);
  unjoin(before, links_[i]);
  joinLinks(links_[j], links_[i]);
  joinLinks(before, after);

  std::unique_ptr<Amoeba> d(new Amoeba(*this, id));
  for (b2Body* b : give) d->adopt(b);
  d->parts_.assign(give.size(), Part::Wing);
  links_ = keep;
  parts_.assign(keep.size(), Part::Wing);
  updateOutline();
  d->updateOutline();

  // A particle in neither loop (caught in the seam between the two closing joints) goes to the
  // nearer centroid and is moved toward it until it is inside, by a fraction of its radius a time;
  // so is one inside but on a closing joint's link circles, which would push it out across the seam.
  b2Vec2* pos = particles_->GetPositionBuffer();
  const int32 total = particles_->GetParticleCount();
  const float clear = linkRadius() + particles_->GetRadius();
  auto offSeam = [&](const Amoeba& to, b2Vec2 p) {
    const b2Vec2 a = to.outline_.back(), b = to.outline_.front(), ab = b - a;
    const float t = std::fmin(1.0f, std::fmax(0.0f, b2Dot(p - a, ab) / std::fmax(1e-6f, ab.LengthSquared())));
    return (p - (a + t * ab)).LengthSquared() >= clear * clear;
  };
  std::vector<bool> toDaughter(size_t(std::max(total, 0)));
  for (int32 k = 0; k < total; ++k) {
    const bool inD = pointInPolygon(d->outline_.data(), d->outline_.size(), pos[k]);
    const bool inThis = pointInPolygon(outline_.data(), outline_.size(), pos[k]);
    const bool theirs = inD != inThis ? inD : (pos[k] - d->centroid_).LengthSquared() < (pos[k] - centroid_).LengthSquared();
    toDaughter[size_t(k)] = theirs;
    const Amoeba& to = theirs ? *d : *this;
    if ((inD || inThis) && offSeam(to, pos[k])) continue;
    b2Vec2 in = to.centroid_ - pos[k];
    if (in.Normalize() < 1e-3f) continue;
    for (int step = 0; step < 64 && !(pointInPolygon(to.outline_.data(), to.outline_.size(), pos[k]) && offSeam(to, pos[k]));
         ++step)
      pos[k] += 0.5f * particles_->GetRadius() * in;
    // Then past the chain circle it may overlap, which would push it back out.
    if (!inD && !inThis) pos[k] += 2 * (spec_.chain.linkRadius + particles_->GetRadius()) * in;
  }
  const int32_t given = handOver(*d, [&](int32 k) { return toDaughter[size_t(k)]; });

  const double share = total > 0 ? double(given) / double(total) : 0.5;
  membrane_ = d->membrane_ = 1;
  d->cytoplasm_ = cytoplasm_ * share;
  cytoplasm_ -= d->cytoplasm_;
  d->pendingParticles_ = int(std::lround(pendingParticles_ * share));
  pendingParticles_ -= d->pendingParticles_;
  // The area target goes by the two loops' areas, which the furrow's lobes held (pinch), not by
  // particle share: the cytoplasm need not fill both lobes alike (an object held in one), and a
  // daughter whose target was its particles' share was crushed from its loop's area in a few
  // steps (its particles pressed out) while its sister swelled.
  if (area_) {
    const CellArea::Held held = area_->held();
    const float per = area_->perParticle();
    const float kept = std::fmax(0.0f, polygonArea(outline_.data(), outline_.size()));
    const float given = std::fmax(0.0f, polygonArea(d->outline_.data(), d->outline_.size()));
    const float loop = kept + given > 0 ? given / (kept + given) : float(share);
    area_ = std::make_unique<CellArea>(world_, links_, held * (1 - loop), per);
    d->area_ = std::make_unique<CellArea>(world_, d->links_, held * loop, per);
  }
  return d;
}

void Amoeba::pinch(size_t i, size_t j) {
  if (!area_) return;
  area_->pinch(links_, links_[i], links_[j], chordShare(outline_, i, j));
}

void Amoeba::unpinch() {
  if (area_) area_->unpinch(links_);
}

void Amoeba::fuse(Amoeba& other, size_t a, size_t b) {
  settleUnfolding();
  other.settleUnfolding();
  const size_t n = links_.size(), m = other.links_.size();
  if (area_) area_->detach();
  if (other.area_) other.area_->detach();
  b2Body* a0 = links_[a];
  b2Body* a1 = links_[(a + 1) % n];
  b2Body* b0 = other.links_[(b + m - 1) % m];
  b2Body* b1 = other.links_[b];
  unjoin(a0, a1);
  unjoin(b0, b1);
  joinLinks(a0, b1);
  joinLinks(b0, a1);
  std::vector<b2Body*> loop;
  for (size_t k = 1; k <= n; ++k) loop.push_back(links_[(a + k) % n]); // a + 1 ... a
  links_ = loop;
  for (size_t k = 0; k < m; ++k) adopt(other.links_[(b + k) % m]); // b ... b - 1
  other.links_.clear();
  other.parts_.clear();
  other.outline_.clear();
  parts_.assign(links_.size(), Part::Wing);

  other.handOver(*this, [](int32) { return true; });
  // The joined cell keeps both membranes for now (more than the growth law gives one cell of the
  // sum), until division.h has drawn them in and settleMembrane() sheds the surplus links.
  membrane_ = (std::sqrt(cytoplasm_) * membrane_ + std::sqrt(other.cytoplasm_) * other.membrane_) /
              std::sqrt(cytoplasm_ + other.cytoplasm_);
  cytoplasm_ += other.cytoplasm_;
  pendingParticles_ += other.pendingParticles_;
  other.cytoplasm_ = 0;
  other.pendingParticles_ = 0;
  if (area_) {
    const CellArea::Held held = other.area_ ? area_->held() + other.area_->held() : area_->held();
    area_ = std::make_unique<CellArea>(world_, links_, held, area_->perParticle());
  }
  other.area_.reset();
  held_ += other.held_;
  consumedAgar += other.consumedAgar;
  consumedRigid += other.consumedRigid;
  consumedArea += other.consumedArea;
  meals_ = std::max(meals_, other.meals_);
  updateOutline();
}

float Amoeba::slimRestLength() const {
  const double perimeter = double(initialLinks_) * initialRestLength_ * std::sqrt(cytoplasm_ / initialParticles_) * heldRoomFactor();
  return float(perimeter / double(links_.size())) * scale_;
}

void Amoeba::settleMembrane() {
  // As a quality change to the level it is at: the chain is resampled along its outline (whose
  // perimeter the drawn-in links now give) to the growth law's link count and rest length.
  membrane_ = 1;
  reparameterize(linkScale_, particleScale_);
}

} // namespace phago
