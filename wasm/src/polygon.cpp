#include "polygon.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace phago {

bool pointInPolygon(const b2Vec2* v, size_t n, b2Vec2 p) {
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const b2Vec2 a = v[i], b = v[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      // Half-open rule on y, so a ray through a vertex counts it once.
      const float x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (std::fabs(p.x - x) <= 1e-6f * (1 + std::fabs(x))) return true; // on the edge
      if (p.x < x) inside = !inside;
    } else if (a.y == p.y && b.y == p.y && p.x >= std::fmin(a.x, b.x) && p.x <= std::fmax(a.x, b.x)) {
      return true; // on a horizontal edge
    } else if (a.x == p.x && a.y == p.y) {
      return true; // on a vertex
    }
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

} // namespace phago
