#include "cell_area.h"

#include <algorithm>

#include "polygon.h"

namespace phago {

CellArea::CellArea(b2World& world, const std::vector<b2Body*>& links, int particles) : world_(world) {
  std::vector<b2Vec2> outline;
  for (const b2Body* b : links) outline.push_back(b->GetPosition());
  held_.cytoplasm = polygonArea(outline.data(), outline.size());
  perParticle_ = particles > 0 ? held_.cytoplasm / float(particles) : 0;
  attach(links);
}

CellArea::CellArea(b2World& world, const std::vector<b2Body*>& links, const Held& held, float perParticle)
    : world_(world), held_(held), perParticle_(perParticle) {
  attach(links);
}

void CellArea::detach() {
  if (joint_) world_.DestroyJoint(joint_);
  if (lobe_) world_.DestroyJoint(lobe_);
  joint_ = lobe_ = nullptr;
}

void CellArea::attach(const std::vector<b2Body*>& links) {
  detach();
  auto hold = [&](const std::vector<b2Body*>& loop, float area) {
    b2ConstantVolumeJointDef def;
    def.Initialize(loop.data(), int32(loop.size()), area);
    return static_cast<b2ConstantVolumeJoint*>(world_.CreateJoint(&def));
  };
  const size_t n = links.size();
  const size_t a = size_t(std::find(links.begin(), links.end(), waist_[0]) - links.begin());
  const size_t b = size_t(std::find(links.begin(), links.end(), waist_[1]) - links.begin());
  if (a == n || b == n) {
    joint_ = hold(links, target());
    return;
  }
  // Both lobes hold the waist's two links: each loop is closed by the chord between them.
  const auto lobes = chordLoops(links, a, b);
  joint_ = hold(lobes[0], share_ * target());
  lobe_ = hold(lobes[1], (1 - share_) * target());
}

void CellArea::pinch(const std::vector<b2Body*>& links, const b2Body* a, const b2Body* b, float share) {
  waist_[0] = a;
  waist_[1] = b;
  share_ = share;
  attach(links);
}

void CellArea::unpinch(const std::vector<b2Body*>& links) {
  waist_[0] = waist_[1] = nullptr;
  share_ = 1;
  attach(links);
}

void CellArea::setInclusions(float area) {
  const float most = kInclusionRate * held_.cytoplasm;
  setTarget({held_.cytoplasm, held_.inclusions + b2Clamp(area - held_.inclusions, -most, most), held_.room});
}

void CellArea::setTarget(const Held& held) {
  held_ = held;
  if (joint_) joint_->SetTargetArea(share_ * target());
  if (lobe_) lobe_->SetTargetArea((1 - share_) * target());
}

} // namespace phago
