#include "state_buffer.h"

#include <algorithm>

#include "absorption.h"
#include "body_tag.h"
#include "chemical_field.h"
#include "division.h"
#include "phago.h"

namespace phago {

namespace L = layout;

// The core's enums are the layout's values (wasm/schema/state_layout.json).
static_assert(L::kMagic == PHAGO_STATE_MAGIC && L::kVersion == PHAGO_STATE_VERSION);
static_assert(uint32_t(Stage::Free) == L::stage::kFree && uint32_t(Stage::Absorbing) == L::stage::kAbsorbing &&
              uint32_t(Stage::Absorbed) == L::stage::kAbsorbed && uint32_t(Stage::Consuming) == L::stage::kConsuming);
static_assert(uint32_t(EventType::ParticleLeaked) == L::event_type::kParticleLeaked &&
              uint32_t(EventType::AbsorptionStarted) == L::event_type::kAbsorptionStarted &&
              uint32_t(EventType::Absorbed) == L::event_type::kAbsorbed &&
              uint32_t(EventType::Consumed) == L::event_type::kConsumed &&
              uint32_t(EventType::ImproperEntry) == L::event_type::kImproperEntry &&
              uint32_t(EventType::AbsorptionFailed) == L::event_type::kAbsorptionFailed &&
              uint32_t(EventType::Divided) == L::event_type::kDivided &&
              uint32_t(EventType::Fused) == L::event_type::kFused &&
              uint32_t(EventType::EngulfingStarted) == L::event_type::kEngulfingStarted &&
              uint32_t(EventType::Engulfed) == L::event_type::kEngulfed &&
              uint32_t(EventType::EngulfingFailed) == L::event_type::kEngulfingFailed);
static_assert(uint32_t(ObjectKind::Agar) == L::object_kind::kAgar &&
              uint32_t(ObjectKind::RigidCell) == L::object_kind::kRigidCell &&
              uint32_t(ObjectKind::Particle) == L::object_kind::kParticle &&
              uint32_t(ObjectKind::Bacterium) == L::object_kind::kBacterium &&
              uint32_t(ObjectKind::Amoeba) == L::object_kind::kAmoeba);
static_assert(uint32_t(Remodel::None) == L::remodel::kNone && uint32_t(Remodel::Dividing) == L::remodel::kDividing &&
              uint32_t(Remodel::Fusing) == L::remodel::kFusing);

// A storm of events (thousands of leaks in a broken scene) must not balloon the buffer.
constexpr size_t kMaxEventsPerCall = 1024;

void StateBuffer::begin() {
  words_.assign(L::kHeaderWords, 0);
  for (uint32_t& c : counts_) c = 0;
  open_ = -1;
  L::header::setMagic(header(), L::kMagic);
  L::header::setVersion(header(), L::kVersion);
  L::header::setHeaderWords(header(), L::kHeaderWords);
}

void StateBuffer::open(L::Section s) {
  open_ = int(s);
  entry(uint32_t(s))[L::table::kOffset] = uint32_t(words_.size());
  entry(uint32_t(s))[L::table::kStride] = L::kStride[uint32_t(s)];
}

uint32_t* StateBuffer::record() {
  const size_t at = words_.size();
  words_.resize(at + L::kStride[open_], 0);
  entry(uint32_t(open_))[L::table::kCount] = ++counts_[open_];
  return &words_[at];
}

void StateBuffer::finish() {
  // Unopened sections point at the end with count 0, so every offset is in range.
  // Unopened optional ones keep stride 0, as reserved entries have, so a world without them writes
  // the bytes it wrote before they existed.
  for (uint32_t s = 0; s < L::kSectionCount; ++s) {
    if (entry(s)[L::table::kOffset] == 0) {
      entry(s)[L::table::kOffset] = uint32_t(words_.size());
      entry(s)[L::table::kStride] = L::kOptional[s] ? 0 : L::kStride[s];
    }
  }
  L::header::setTotalWords(header(), uint32_t(words_.size()));
  // FNV-1a over every byte of the buffer with the hash word zero: the determinism fingerprint
  // that replays and cross-build checks compare.
  uint32_t h = 2166136261u;
  for (uint32_t w : words_)
    for (int b = 0; b < 4; ++b) h = (h ^ ((w >> (8 * b)) & 0xffu)) * 16777619u;
  L::header::setHash(header(), h);
}

namespace {

void writeHeader(uint32_t* h, const Population& pop, const Absorption& absorption, const Division& division,
                 const WorldFacts& f) {
  int32_t player = -1;
  for (size_t i = 0; i < pop.amoebas.size(); ++i)
    if (pop.amoebas[i].get() == f.player) player = int32_t(i);
  uint32_t dormant = 0;
  for (const auto& r : pop.rigidCells) dormant += r->dormant;
  L::header::setFrame(h, f.frame);
  L::header::setTime(h, f.time);
  L::header::setTimeStep(h, f.timeStep);
  L::header::setPlayerIndex(h, player);
  L::header::setDynamicBodies(h, f.dynamicBodies);
  L::header::setLeaked(h, f.leaked);
  L::header::setBoundsMinX(h, f.dishMin.x);
  L::header::setBoundsMinY(h, f.dishMin.y);
  L::header::setBoundsMaxX(h, f.dishMax.x);
  L::header::setBoundsMaxY(h, f.dishMax.y);
  L::header::setParticlesInWorld(h, f.particles);
  L::header::setImproperEntries(h, absorption.improperEntries());
  L::header::setFullDetailPlatelets(h, f.fullDetailPlatelets);
  L::header::setDormantRigidCells(h, dormant);
  L::header::setSubsteps(h, f.substeps);
  if (f.chemistry) {
    L::header::setChemistryColumns(h, uint32_t(f.chemistry->columns()));
    L::header::setChemistryRows(h, uint32_t(f.chemistry->rows()));
    if (f.player) L::header::setPlayerConcentration(h, f.chemistry->concentration(f.player->centroid()));
  }
  L::header::setPlayerCells(h, division.playerCells(pop));
}

void writeVertex(uint32_t* r, b2Vec2 v) {
  L::vertex::setX(r, v.x);
  L::vertex::setY(r, v.y);
}

// Issue 17: who can eat whom, as the danger and prey markers show it.
uint32_t rivalFlags(const Amoeba& a, const Population& pop, const Absorption& absorption) {
  namespace F = L::amoeba_flags;
  const Amoeba* player = nullptr;
  for (const auto& c : pop.amoebas)
    if (c->isPlayer()) player = c.get();
  const uint32_t prey = absorption.engulfing(a);
  uint32_t f = (a.isRival() ? F::kRival : 0) | (prey ? F::kEngulfing : 0) |
               (a.stage == Stage::Absorbing ? F::kBeingEngulfed : 0) | (a.stage >= Stage::Absorbed ? F::kEngulfed : 0);
  if (player && player != &a) {
    const bool free = a.stage == Stage::Free && player->stage == Stage::Free && a.isRival();
    if (free && absorption.bigEnough(a, *player)) f |= F::kCanEatPlayer;
    if (free && absorption.bigEnough(*player, a)) f |= F::kPlayerCanEat;
    if (prey == player->id()) f |= F::kEngulfingPlayer;
  }
  return f;
}

void writeAmoeba(uint32_t* r, const Amoeba& a, const Population& pop, const Absorption& absorption,
                 const Division& division, float time, uint32_t firstVertex, uint32_t firstParticle) {
  uint32_t agarInside = 0, rigidInside = 0;
  for (const auto& g : pop.agar) agarInside += g->owner == a.id() && g->stage >= Stage::Absorbed;
  for (const auto& c : pop.rigidCells) rigidInside += c->owner == a.id() && c->stage >= Stage::Absorbed;
  namespace A = L::amoeba;
  namespace F = L::amoeba_flags;
  A::setId(r, a.id());
  A::setFirstVertex(r, firstVertex);
  A::setVertexCount(r, uint32_t(a.outline().size()));
  A::setFirstParticle(r, firstParticle);
  A::setParticleCount(r, uint32_t(a.particleCount()));
  A::setCentroidX(r, a.centroid().x);
  A::setCentroidY(r, a.centroid().y);
  A::setArea(r, a.area());
  A::setLinkRadius(r, a.linkRadius());
  A::setLeaked(r, a.outside());
  A::setFlags(r, (a.isPlayer() ? F::kPlayer : 0) | (a.moving() ? F::kMoving : 0) |
                     (absorption.consuming(a) ? F::kConsuming : 0) | (a.frozen ? F::kFrozen : 0) |
                     (division.canDivide(pop, a) ? F::kCanDivide : 0) | rivalFlags(a, pop, absorption));
  A::setGoalX(r, a.goal().x);
  A::setGoalY(r, a.goal().y);
  A::setMaxStretch(r, a.maxStretch());
  A::setAgarInside(r, agarInside);
  A::setRigidInside(r, rigidInside);
  A::setAgarConsumed(r, a.consumedAgar);
  A::setRigidConsumed(r, a.consumedRigid);
  A::setAreaConsumed(r, a.consumedArea);
  A::setStartParticles(r, uint32_t(a.initialParticles()));
  A::setRemodel(r, uint32_t(division.stage(a.id())));
  A::setRemodelProgress(r, division.progress(a.id()));
  A::setFuseCooldown(r, a.isPlayer() ? division.fuseCooldown(a, time) : 0);
}

void writePlatelet(uint32_t* r, const Platelet& p, uint32_t firstVertex) {
  namespace S = L::soft_body;
  const b2Body* k = p.kernel();
  S::setId(r, p.id());
  S::setKind(r, L::soft_body_kind::kPlatelet);
  S::setFirstVertex(r, firstVertex);
  S::setVertexCount(r, uint32_t(p.vertexCount()));
  S::setKernelX(r, k->GetPosition().x);
  S::setKernelY(r, k->GetPosition().y);
  S::setKernelRadius(r, p.kernelRadius());
  S::setSatelliteRadius(r, p.satelliteRadius());
  S::setAngle(r, k->GetAngle());
  S::setAnchorX(r, p.anchor().x);
  S::setAnchorY(r, p.anchor().y);
  S::setRestRadius(r, p.restRadius());
  S::setStage(r, L::stage::kFree);
  S::setScale(r, 1.0f);
}

void writeRigidCell(uint32_t* r, const RigidCell& c, bool absorbable, uint32_t firstVertex) {
  namespace S = L::soft_body;
  const b2Vec2 k = c.kernel()->GetPosition();
  b2Vec2 heading = c.outer()[size_t(c.front())]->GetPosition() - k;
  heading.Normalize();
  S::setId(r, c.id());
  S::setKind(r, L::soft_body_kind::kRigidCell);
  S::setFirstVertex(r, firstVertex);
  S::setVertexCount(r, uint32_t(c.outer().size()));
  S::setKernelX(r, k.x);
  S::setKernelY(r, k.y);
  S::setKernelRadius(r, c.kernelRadius());
  S::setSatelliteRadius(r, c.satelliteRadius());
  S::setAngle(r, c.kernel()->GetAngle());
  S::setAnchorX(r, heading.x);
  S::setAnchorY(r, heading.y);
  S::setRestRadius(r, 0.5f * c.length() * c.scale());
  S::setFrontIndex(r, uint32_t(c.front()));
  S::setStage(r, uint32_t(c.stage));
  S::setScale(r, c.scale());
  S::setFlags(r, (absorbable ? L::soft_body_flags::kAbsorbable : 0) |
                     (c.improperlyInside ? L::soft_body_flags::kImproper : 0));
  S::setOwner(r, c.owner);
}

void writeAgar(uint32_t* r, const Agar& g) {
  L::agar::setX(r, g.position().x);
  L::agar::setY(r, g.position().y);
  L::agar::setRadius(r, g.radius * g.scale());
  L::agar::setId(r, g.id());
  L::agar::setStage(r, uint32_t(g.stage));
  L::agar::setOwner(r, g.owner);
}

void writeBacterium(uint32_t* r, const Bacterium& b) {
  namespace B = L::bacterium;
  B::setId(r, b.id());
  B::setX(r, b.position().x);
  B::setY(r, b.position().y);
  B::setAngle(r, b.angle());
  B::setLength(r, b.spec().length * b.scale());
  B::setWidth(r, b.spec().width * b.scale());
  B::setSegments(r, uint32_t(b.spec().segments));
  B::setStage(r, uint32_t(b.stage));
  B::setOwner(r, b.owner);
  B::setFlags(r, b.tumbling() ? L::bacterium_flags::kTumbling : 0);
}

void writeParticle(uint32_t* r, const Amoeba& a, int32 i) {
  const b2ParticleSystem& ps = a.particles();
  const b2Vec2 p = ps.GetPositionBuffer()[i];
  const b2ParticleColor c = ps.GetColorBuffer()[i];
  const ParticleTag& tag = a.particleTag(i);
  L::particle::setX(r, p.x);
  L::particle::setY(r, p.y);
  L::particle::setRadius(r, ps.GetRadius() * particleSizeFactor(tag.id));
  L::particle::setTint(r, uint32_t(c.r) | uint32_t(c.g) << 8 | uint32_t(c.b) << 16 | uint32_t(c.a) << 24);
  L::particle::setId(r, tag.id);
  L::particle::setPhysicalRadius(r, ps.GetRadius());
  L::particle::setGeneration(r, tag.generation);
  L::particle::setCell(r, a.id());
}

void writeEvent(uint32_t* r, const Event& e) {
  L::event::setType(r, uint32_t(e.type));
  L::event::setSubject(r, e.subject);
  L::event::setX(r, e.x);
  L::event::setY(r, e.y);
  L::event::setKind(r, uint32_t(e.kind));
  L::event::setSize(r, e.size);
  L::event::setCell(r, e.cell);
}

} // namespace

void writeState(StateBuffer& s, const Population& pop, const Absorption& absorption, const Division& division,
                const EventList& events, const WorldFacts& facts) {
  s.begin();
  writeHeader(s.header(), pop, absorption, division, facts);

  s.open(L::Section::Vertices);
  for (const auto& a : pop.amoebas)
    for (const b2Vec2& v : a->outline()) writeVertex(s.record(), v);
  for (const auto& p : pop.platelets)
    for (int i = 0; i < p->vertexCount(); ++i) writeVertex(s.record(), p->vertex(i));
  for (const auto& c : pop.rigidCells)
    for (const b2Body* b : c->outer()) writeVertex(s.record(), b->GetPosition());

  s.open(L::Section::Amoebas);
  uint32_t firstVertex = 0, firstParticle = 0;
  for (const auto& a : pop.amoebas) {
    writeAmoeba(s.record(), *a, pop, absorption, division, facts.time, firstVertex, firstParticle);
    firstVertex += uint32_t(a->outline().size());
    firstParticle += uint32_t(a->particleCount());
  }

  s.open(L::Section::SoftBodies);
  for (const auto& p : pop.platelets) {
    writePlatelet(s.record(), *p, firstVertex);
    firstVertex += uint32_t(p->vertexCount());
  }
  for (const auto& c : pop.rigidCells) {
    const bool absorbable = facts.player && absorption.canAbsorb(pop, *facts.player, *c);
    writeRigidCell(s.record(), *c, absorbable, firstVertex);
    firstVertex += uint32_t(c->outer().size());
  }

  s.open(L::Section::Agar);
  for (const auto& g : pop.agar) writeAgar(s.record(), *g);

  s.open(L::Section::Particles);
  for (const auto& a : pop.amoebas)
    for (int32 i = 0; i < a->particleCount(); ++i) writeParticle(s.record(), *a, i);

  s.open(L::Section::Events);
  const size_t shown = std::min(events.size(), kMaxEventsPerCall);
  for (size_t i = 0; i < shown; ++i) writeEvent(s.record(), events[i]);

  if (facts.bacteria) {
    s.open(L::Section::Bacteria);
    for (const auto& b : pop.bacteria) writeBacterium(s.record(), *b);
  }
  if (facts.chemistry) {
    s.open(L::Section::Chemistry);
    for (float c : facts.chemistry->values()) L::chemistry_cell::setConcentration(s.record(), c);
  }
  s.finish();
}

} // namespace phago
