// The amoeboid cell's area constraint (issue 13): the cytoplasm is nearly incompressible, so the
// chain holds a target area. A b2ConstantVolumeJoint over the links (added to LiquidFun by
// wasm/third_party/liquidfun-constant-volume-joint.patch) corrects the area in the solver's
// velocity and position iterations, along the outline normals. The target is the cytoplasm's
// area (the chain's at creation, growing as each particle added brings its share of it) plus
// what the cell holds inside: an object it takes in makes room for itself, as a phagosome does,
// instead of squeezing the cytoplasm it cannot compress.
#pragma once
#include <Box2D/Box2D.h>

#include <vector>

namespace phago {

class CellArea {
public:
  // What the target is made of; division hands each daughter a share
  // of every part, fusion adds them.
  struct Held {
    float cytoplasm = 0, inclusions = 0, room = 0;
    Held operator*(float share) const { return {cytoplasm * share, inclusions * share, room * share}; }
    Held operator+(const Held& o) const { return {cytoplasm + o.cytoplasm, inclusions + o.inclusions, room + o.room}; }
  };
  // Holds the area of `links` (a counter-clockwise loop) as it is now, shared by `particles`.
  CellArea(b2World& world, const std::vector<b2Body*>& links, int particles);
  // A target handed over (division and fusion): `held`, and `perParticle` per particle added.
  CellArea(b2World& world, const std::vector<b2Body*>& links, const Held& held, float perParticle);
  ~CellArea() { detach(); }
  CellArea(const CellArea&) = delete;
  CellArea& operator=(const CellArea&) = delete;

  // The joint names its bodies: release it before the chain changes, bind it again after.
  void detach();
  void attach(const std::vector<b2Body*>& links);
  // Growth raises the cytoplasm's area smoothly, a batch of particles at a time; nothing lowers it.
  void addParticles(int count) { setTarget({held_.cytoplasm + float(count) * perParticle_, held_.inclusions, held_.room}); }
  // New particles of another radius carry the same area in a different number.
  void rescaleParticles(float oldRadius, float newRadius) {
    perParticle_ *= (newRadius * newRadius) / (oldRadius * oldRadius);
  }
  // The area of the objects inside (absorbing or absorbed, at their current scale; not those
  // being digested, World::inclusions). The target follows it by at most kInclusionRate of the
  // cytoplasm's area a step, so an object taken in or let go changes the cell smoothly.
  void setInclusions(float area);
  static constexpr float kInclusionRate = 0.005f;
  // An amoeba engulfed by this cell takes room inside it (absorption.cpp holdRoom sets how much,
  // smoothly as it is pulled in and as it shrinks): `area` more is held while it is there.
  void addRoom(float area) { setTarget({held_.cytoplasm, held_.inclusions, held_.room + area}); }
  // Engulfment scales the whole cell: everything it holds and each particle's share by `factor`.
  void rescale(float factor) {
    perParticle_ *= factor;
    setTarget(held_ * factor);
  }
  // A dividing cell's furrow (division.h): while the waist between links `a` and `b` closes, the
  // lobes either side of the chord a-b each hold their part of the target, `share` the loop from a
  // to b. One target for both let the smaller lobe, whose tighter curve presses harder, empty into
  // the larger: a cut of 30-70 % ended 22-78 %, its larger daughter's chain too short to hold it.
  void pinch(const std::vector<b2Body*>& links, const b2Body* a, const b2Body* b, float share);
  void unpinch(const std::vector<b2Body*>& links);
  float cytoplasm() const { return held_.cytoplasm; }
  float target() const { return held_.cytoplasm + held_.inclusions + held_.room; }
  float perParticle() const { return perParticle_; }
  const Held& held() const { return held_; }

private:
  void setTarget(const Held& held);

  b2World& world_;
  b2ConstantVolumeJoint* joint_ = nullptr;
  b2ConstantVolumeJoint* lobe_ = nullptr; // while pinched: joint_ holds the loop a..b, lobe_ b..a
  const b2Body* waist_[2] = {nullptr, nullptr};
  float share_ = 1;
  Held held_;
  float perParticle_ = 0;
};

} // namespace phago
