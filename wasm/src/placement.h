// Seeded scattering of non-overlapping circles inside a rectangle: how scenes place objects
// given only a count. A uniform grid keeps thousands of placements fast.
#pragma once
#include <Box2D/Box2D.h>

#include <vector>

namespace phago {

class Rng;

class Placer {
public:
  // `cell` must be at least the largest gap tested between two small circles.
  Placer(b2Vec2 min, b2Vec2 max, float cell);

  void reserve(b2Vec2 centre, float radius);
  // Finds a free spot for a circle of `radius` keeping `clearance` from every other; false if
  // none was found in a bounded number of tries.
  bool place(Rng& rng, float radius, float clearance, b2Vec2& out);

private:
  struct Circle {
    b2Vec2 c;
    float r;
  };
  bool free(b2Vec2 c, float r, float clearance) const;
  int cellIndex(int ix, int iy) const { return iy * nx_ + ix; }

  b2Vec2 min_, max_;
  float cell_;
  int nx_, ny_;
  std::vector<std::vector<Circle>> grid_;
  std::vector<Circle> large_; // circles wider than a cell, tested against everything
};

} // namespace phago
