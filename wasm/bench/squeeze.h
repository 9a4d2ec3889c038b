// The gap squeeze (issue 13): a lone cell with a scene's player spec crawls through a gap
// narrower than its diameter between two fixed walls. A cell that keeps its area must elongate
// to pass; one that does not simply shrinks. Used by the bench's accuracy table and the tests.
#pragma once
#include <Box2D/Box2D.h>

#include <cmath>
#include <memory>
#include <string>

#include "body_tag.h"
#include "collision.h"
#include "phago.h"
#include "polygon.h"
#include "quality.h"
#include "scene.h"
#include "world.h"

namespace phago::bench {

// The cell's outer diameter at creation: chain circle centres on `radius`, plus their radius.
inline float cellDiameter(const AmoebaSpec& cell) { return 2 * (cell.radius + cell.chain.linkRadius); }

// Elongation: the ratio of the outline's principal axes (square roots of its point covariance's
// eigenvalues); 1 for a circle.
inline float elongation(const std::vector<b2Vec2>& o) {
  b2Vec2 mean(0, 0);
  for (const b2Vec2& p : o) mean += p;
  mean *= 1.0f / float(o.size());
  float xx = 0, xy = 0, yy = 0;
  for (const b2Vec2& p : o) {
    const b2Vec2 d = p - mean;
    xx += d.x * d.x, xy += d.x * d.y, yy += d.y * d.y;
  }
  const float mid = 0.5f * (xx + yy), half = std::sqrt(0.25f * (xx - yy) * (xx - yy) + xy * xy);
  return std::sqrt((mid + half) / std::fmax(1e-6f, mid - half));
}

// Roundness 4*pi*A/P^2 of the outline: 1 for a circle, lower for the irregular outline of a crawling cell.
inline float roundness(const std::vector<b2Vec2>& o) {
  float perimeter = 0;
  for (size_t k = 0; k < o.size(); ++k) perimeter += (o[(k + 1) % o.size()] - o[k]).Length();
  return 4 * b2_pi * polygonArea(o.data(), o.size()) / (perimeter * perimeter);
}

struct Squeeze {
  float gap = 0;          // the gap's width, world units
  bool passed = false;    // every chain link got beyond the walls
  float seconds = 0;      // simulated time to pass (the time limit if it did not)
  float areaDrift = 0;    // largest |polygon area - initial| / initial on the way
  float elongation = 1;   // largest principal axis ratio on the way
  float maxStretch = 1;   // largest link length / rest length
  uint32_t maxOutside = 0; // most particles outside the chain at once
};

// The cell starts 30 units before a 4-unit-thick wall with a gap of `gapFraction` of its
// diameter in the middle and crawls toward a goal 40 units beyond it.
inline std::unique_ptr<World> squeezeWorld(const AmoebaSpec& cell, const QualitySpec& q, float gapFraction, float& gap) {
  SceneSpec scene;
  scene.dish.width = 140;
  scene.dish.height = 90;
  scene.amoebas.push_back(cell);
  AmoebaSpec& a = scene.amoebas.back();
  a.x = -30, a.y = 0, a.player = true;
  std::string error;
  std::unique_ptr<World> w = World::create(scene, 1, error);
  if (!w || !w->setQuality(q, error)) return nullptr;
  gap = gapFraction * cellDiameter(cell);
  b2BodyDef def;
  b2Body* walls = w->box2d().CreateBody(&def);
  tag(walls, Kind::Wall, 0);
  b2PolygonShape box;
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.friction = 0.3f;
  fixture.filter.categoryBits = kWall;
  const float half = 0.5f * scene.dish.height, length = half - 0.5f * gap;
  for (float side : {1.0f, -1.0f}) {
    box.SetAsBox(2, 0.5f * length, b2Vec2(0, side * (0.5f * gap + 0.5f * length)), 0);
    walls->CreateFixture(&fixture);
  }
  return w;
}

inline Squeeze squeeze(const AmoebaSpec& cell, const QualitySpec& q, float gapFraction = 0.75f, float limit = 40) {
  Squeeze s;
  auto w = squeezeWorld(cell, q, gapFraction, s.gap);
  if (!w) return s;
  const Amoeba& a = *w->player();
  const float area0 = polygonArea(a.outline().data(), a.outline().size());
  while (w->time() < limit) {
    w->setInput(b2Vec2(40, 0), PHAGO_BUTTON_MOVE);
    w->step(1);
    const auto& o = a.outline();
    s.areaDrift = std::fmax(s.areaDrift, std::fabs(polygonArea(o.data(), o.size()) - area0) / area0);
    s.elongation = std::fmax(s.elongation, elongation(o));
    s.maxStretch = std::fmax(s.maxStretch, a.maxStretch());
    s.maxOutside = std::max(s.maxOutside, a.outside());
    float behind = b2_maxFloat;
    for (const b2Vec2& p : o) behind = std::fmin(behind, p.x);
    if (behind > 2 + a.spec().chain.linkRadius) {
      s.passed = true;
      break;
    }
  }
  s.seconds = float(w->time());
  return s;
}

} // namespace phago::bench
