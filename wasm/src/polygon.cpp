#include "polygon.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace phago {

namespace {

// One edge's part in the ray cast: 1 if the point is on it, -1 if the ray to +x crosses it, else 0.
// An edge runs from a = v[i] to b = v[i - 1], in that order, wherever it is tested.
inline int edgeRay(b2Vec2 a, b2Vec2 b, b2Vec2 p) {
  if ((a.y > p.y) != (b.y > p.y)) {
    // Half-open rule on y, so a ray through a vertex counts it once.
    const float x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
    if (std::fabs(p.x - x) <= 1e-6f * (1 + std::fabs(x))) return 1; // on the edge
    return p.x < x ? -1 : 0;
  }
  if (a.y == p.y && b.y == p.y && p.x >= std::fmin(a.x, b.x) && p.x <= std::fmax(a.x, b.x))
    return 1; // on a horizontal edge
  if (a.x == p.x && a.y == p.y) return 1; // on a vertex
  return 0;
}

} // namespace

bool pointInPolygon(const b2Vec2* v, size_t n, b2Vec2 p) {
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const int e = edgeRay(v[i], v[j], p);
    if (e > 0) return true;
    if (e < 0) inside = !inside;
  }
  return inside;
}

void PolygonBands::build(const b2Vec2* v, size_t n) {
  v_ = v;
  n_ = n;
  plain_ = false;
  if (n < 3) return;
  minY_ = maxY_ = v[0].y;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y)) {
      plain_ = true;
      return;
    }
    minY_ = std::fmin(minY_, v[i].y);
    maxY_ = std::fmax(maxY_, v[i].y);
  }
  bands_ = maxY_ > minY_ ? int(n) : 1;
  scale_ = maxY_ > minY_ ? float(bands_) / (maxY_ - minY_) : 0;
  start_.assign(size_t(bands_) + 1, 0);
  for (size_t i = 0, j = n - 1; i < n; j = i++)
    for (int k = band(std::fmin(v[i].y, v[j].y)), last = band(std::fmax(v[i].y, v[j].y)); k <= last; ++k) ++start_[size_t(k) + 1];
  for (size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
  edges_.resize(start_.back());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (size_t i = 0, j = n - 1; i < n; j = i++)
    for (int k = band(std::fmin(v[i].y, v[j].y)), last = band(std::fmax(v[i].y, v[j].y)); k <= last; ++k)
      edges_[fill_[size_t(k)]++] = uint32_t(i);
}

int PolygonBands::band(float y) const {
  // Monotonic in y, so an edge spanning [lo, hi] is filed in every band a y in it maps to.
  return std::clamp(int((y - minY_) * scale_), 0, bands_ - 1);
}

bool PolygonBands::contains(b2Vec2 p) const {
  if (n_ < 3) return false;
  if (plain_) return pointInPolygon(v_, n_, p);
  // Beyond the outline's y range no edge can cross the ray or hold the point (nor for a NaN).
  if (!(p.y >= minY_ && p.y <= maxY_)) return false;
  const int k = band(p.y);
  // Every edge whose y range holds p.y is in its band; the others take no part in the ray cast,
  // and the answer does not depend on the order the edges are tested in.
  bool inside = false;
  for (uint32_t at = start_[size_t(k)], end = start_[size_t(k) + 1]; at < end; ++at) {
    const size_t i = edges_[at];
    const int e = edgeRay(v_[i], v_[i == 0 ? n_ - 1 : i - 1], p);
    if (e > 0) return true;
    if (e < 0) inside = !inside;
  }
  return inside;
}

float polygonArea(const b2Vec2* v, size_t n) {
  float twice = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) twice += v[j].x * v[i].y - v[i].x * v[j].y;
  return 0.5f * twice;
}

b2Vec2 polygonCentroid(const b2Vec2* v, size_t n) {
  b2Vec2 c(0, 0), mean(0, 0);
  if (n == 0) return c;
  for (size_t i = 0; i < n; ++i) mean += v[i];
  mean *= 1.0f / float(n);
  // Relative to the mean, for precision far from the origin.
  float area = 0;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const b2Vec2 a = v[j] - mean, b = v[i] - mean;
    const float cross = a.x * b.y - b.x * a.y;
    area += cross;
    c += cross * (a + b);
  }
  if (std::fabs(area) < 1e-9f) return mean;
  return mean + (1.0f / (3.0f * area)) * c;
}

namespace {

bool onSegment(b2Vec2 a, b2Vec2 b, b2Vec2 p) {
  return std::fmin(a.x, b.x) <= p.x && p.x <= std::fmax(a.x, b.x) && std::fmin(a.y, b.y) <= p.y &&
         p.y <= std::fmax(a.y, b.y);
}

bool segmentsMeet(b2Vec2 p1, b2Vec2 p2, b2Vec2 q1, b2Vec2 q2) {
  const float d1 = b2Cross(q2 - q1, p1 - q1), d2 = b2Cross(q2 - q1, p2 - q1);
  const float d3 = b2Cross(p2 - p1, q1 - p1), d4 = b2Cross(p2 - p1, q2 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && onSegment(q1, q2, p1)) || (d2 == 0 && onSegment(q1, q2, p2)) ||
         (d3 == 0 && onSegment(p1, p2, q1)) || (d4 == 0 && onSegment(p1, p2, q2));
}

} // namespace

bool isSimplePolygon(const b2Vec2* v, size_t n, size_t crossing[2]) {
  if (n < 4) return true;
  std::vector<std::pair<float, size_t>> edges(n); // left end, edge index
  for (size_t i = 0; i < n; ++i) edges[i] = {std::fmin(v[i].x, v[(i + 1) % n].x), i};
  std::sort(edges.begin(), edges.end());
  for (size_t k = 0; k < n; ++k) {
    const size_t i = edges[k].second;
    const b2Vec2 a = v[i], b = v[(i + 1) % n];
    const float right = std::fmax(a.x, b.x), low = std::fmin(a.y, b.y), high = std::fmax(a.y, b.y);
    for (size_t m = k + 1; m < n && edges[m].first <= right; ++m) {
      const size_t j = edges[m].second;
      if ((i + 1) % n == j || (j + 1) % n == i) continue; // neighbours share a vertex
      const b2Vec2 c = v[j], d = v[(j + 1) % n];
      if (std::fmax(c.y, d.y) < low || std::fmin(c.y, d.y) > high) continue;
      if (segmentsMeet(a, b, c, d)) {
        if (crossing) crossing[0] = std::min(i, j), crossing[1] = std::max(i, j);
        return false;
      }
    }
  }
  return true;
}

float chordShare(const std::vector<b2Vec2>& outline, size_t i, size_t j) {
  const auto loops = chordLoops(outline, i, j);
  const float a0 = std::fmax(0.0f, polygonArea(loops[0].data(), loops[0].size()));
  const float a1 = std::fmax(0.0f, polygonArea(loops[1].data(), loops[1].size()));
  return a0 + a1 > 0 ? a0 / (a0 + a1) : 0.5f;
}

} // namespace phago
