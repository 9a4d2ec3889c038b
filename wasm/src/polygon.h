// Geometry of closed outlines given as vertex runs (chain body centres).
#pragma once
#include <Box2D/Box2D.h>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace phago {

// Ray casting (thesis 3.1.3): a horizontal ray to +x crosses the outline an odd number of times
// iff the point is inside. Points exactly on an edge count as inside.
bool pointInPolygon(const b2Vec2* vertices, size_t count, b2Vec2 point);

// pointInPolygon for many points against one outline (a cell's particles against its chain, each
// step): the edges filed into horizontal bands, so a point tests only the edges whose y range
// holds it. The same answer for every point; `vertices` must outlive the queries.
class PolygonBands {
public:
  void build(const b2Vec2* vertices, size_t count);
  bool contains(b2Vec2 point) const;

private:
  int band(float y) const;

  const b2Vec2* v_ = nullptr;
  size_t n_ = 0;
  bool plain_ = false; // a vertex not finite: every query takes pointInPolygon
  float minY_ = 0, maxY_ = 0, scale_ = 0;
  int bands_ = 0;
  // Band k's edges (by first vertex) are edges_[start_[k] .. start_[k + 1]); kept between builds.
  std::vector<uint32_t> start_, fill_, edges_;
};

// Signed area (positive for counter-clockwise) and area centroid of a simple polygon.
float polygonArea(const b2Vec2* vertices, size_t count);
b2Vec2 polygonCentroid(const b2Vec2* vertices, size_t count);

// True if no two non-adjacent edges of the closed outline cross or touch. A sweep over x: edges
// sorted by their left end, each tested only against those overlapping it in x, so an outline of
// short edges (a chain) costs about n log n. On failure `crossing` gets the two edges' first vertices.
bool isSimplePolygon(const b2Vec2* vertices, size_t count, size_t crossing[2] = nullptr);

// The two loops the chord i-j cuts a closed outline (or the chain of links along it) into, both
// closed by the chord: i..j and j..i, each holding i and j.
template <class T> std::array<std::vector<T>, 2> chordLoops(const std::vector<T>& loop, size_t i, size_t j) {
  const size_t n = loop.size();
  std::array<std::vector<T>, 2> out;
  for (size_t k = i;; k = (k + 1) % n) {
    out[0].push_back(loop[k]);
    if (k == j) break;
  }
  for (size_t k = j;; k = (k + 1) % n) {
    out[1].push_back(loop[k]);
    if (k == i) break;
  }
  return out;
}

// The share of the outline's area on the i..j side of the chord i-j (chordLoops), 0.5 if neither
// loop has any.
float chordShare(const std::vector<b2Vec2>& outline, size_t i, size_t j);

} // namespace phago
