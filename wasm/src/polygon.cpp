#include "polygon.h"

#include <cmath>

namespace phago {

static bool onSegment(b2Vec2 a, b2Vec2 b, b2Vec2 p) {
  const b2Vec2 ab = b - a, ap = p - a;
  const float cross = ab.x * ap.y - ab.y * ap.x;
  const float len2 = ab.LengthSquared();
  if (std::fabs(cross) > 1e-6f * (len2 + 1.0f)) return false;
  const float t = ab.x * ap.x + ab.y * ap.y;
  return t >= 0 && t <= len2;
}

bool pointInPolygon(const b2Vec2* v, size_t n, b2Vec2 p) {
  if (n < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const b2Vec2 a = v[i], b = v[j];
    if (onSegment(a, b, p)) return true;
    // Half-open rule on y so a ray through a vertex counts it once.
    if ((a.y > p.y) != (b.y > p.y)) {
      const float x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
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
