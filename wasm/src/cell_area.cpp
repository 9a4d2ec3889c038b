#include "cell_area.h"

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
  joint_ = nullptr;
}

void CellArea::attach(const std::vector<b2Body*>& links) {
  detach();
  b2ConstantVolumeJointDef def;
  def.Initialize(links.data(), int32(links.size()), target());
  joint_ = static_cast<b2ConstantVolumeJoint*>(world_.CreateJoint(&def));
}

void CellArea::setInclusions(float area) {
  const float most = kInclusionRate * held_.cytoplasm;
  setTarget({held_.cytoplasm, held_.inclusions + b2Clamp(area - held_.inclusions, -most, most), held_.room});
}

void CellArea::setTarget(const Held& held) {
  held_ = held;
  if (joint_) joint_->SetTargetArea(target());
}

} // namespace phago
