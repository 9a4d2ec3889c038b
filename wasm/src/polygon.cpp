#include "polygon.h"

#include <cmath>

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

} // namespace phago
