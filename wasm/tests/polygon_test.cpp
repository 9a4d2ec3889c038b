#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "polygon.h"

using phago::pointInPolygon;

TEST(PointInPolygon, SquareInsideOutsideAndEdges) {
  const b2Vec2 sq[] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(pointInPolygon(sq, 4, {1, 1}));
  EXPECT_FALSE(pointInPolygon(sq, 4, {3, 1}));
  EXPECT_FALSE(pointInPolygon(sq, 4, {-0.1f, 1}));
  EXPECT_TRUE(pointInPolygon(sq, 4, {2, 1})); // on an edge counts as inside
  EXPECT_TRUE(pointInPolygon(sq, 4, {0, 0})); // on a vertex too
}

TEST(PointInPolygon, ConcaveNotchIsOutside) {
  // A "U": the notch between the arms is outside.
  const b2Vec2 u[] = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_FALSE(pointInPolygon(u, 8, {1.5f, 2}));
  EXPECT_TRUE(pointInPolygon(u, 8, {0.5f, 2}));
  EXPECT_TRUE(pointInPolygon(u, 8, {1.5f, 0.5f}));
  // A ray through the notch's vertices at y = 1 and y = 3 is counted once per crossing.
  EXPECT_TRUE(pointInPolygon(u, 8, {0.5f, 1}));
  EXPECT_FALSE(pointInPolygon(u, 8, {-1, 3}));
}

TEST(PolygonArea, CounterClockwiseIsPositive) {
  const b2Vec2 sq[] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_FLOAT_EQ(phago::polygonArea(sq, 4), 4);
  const b2Vec2 c = phago::polygonCentroid(sq, 4);
  EXPECT_NEAR(c.x, 1, 1e-5);
  EXPECT_NEAR(c.y, 1, 1e-5);
}

namespace {

// Every pair of non-adjacent edges, for comparison with the sweep.
bool simpleByEveryPair(const std::vector<b2Vec2>& v) {
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const b2Vec2 p[] = {v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]};
      auto cross = [](b2Vec2 a, b2Vec2 b, b2Vec2 c) { return b2Cross(b - a, c - a); };
      const float d1 = cross(p[2], p[3], p[0]), d2 = cross(p[2], p[3], p[1]);
      const float d3 = cross(p[0], p[1], p[2]), d4 = cross(p[0], p[1], p[3]);
      if (d1 * d2 < 0 && d3 * d4 < 0) return false;
    }
  return true;
}

} // namespace

TEST(SimplePolygon, SquareAndNotchAreSimpleABowTieIsNot) {
  const b2Vec2 sq[] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  EXPECT_TRUE(phago::isSimplePolygon(sq, 4));
  const b2Vec2 u[] = {{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(phago::isSimplePolygon(u, 8));
  const b2Vec2 bow[] = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  size_t crossing[2] = {9, 9};
  EXPECT_FALSE(phago::isSimplePolygon(bow, 4, crossing));
  EXPECT_EQ(crossing[0], 0u);
  EXPECT_EQ(crossing[1], 2u);
}

TEST(SimplePolygon, AChainFoldedOverItselfIsCaughtWhereverTheFoldIs) {
  // A circle of 400 short edges; moving one vertex across the far side makes its two edges cross others.
  std::vector<b2Vec2> ring;
  for (int i = 0; i < 400; ++i) ring.emplace_back(10 * std::cos(i * 2 * b2_pi / 400), 10 * std::sin(i * 2 * b2_pi / 400));
  EXPECT_TRUE(phago::isSimplePolygon(ring.data(), ring.size()));
  for (size_t k : {0u, 101u, 257u, 399u}) {
    std::vector<b2Vec2> folded = ring;
    folded[k] = -1.05f * ring[k];
    EXPECT_FALSE(phago::isSimplePolygon(folded.data(), folded.size())) << "vertex " << k;
  }
}

TEST(SimplePolygon, SweepAgreesWithEveryPairOnRandomOutlines) {
  uint32_t s = 12345;
  auto rnd = [&] { return float((s = s * 1664525u + 1013904223u) >> 8) / 16777216.0f; };
  int simple = 0, crossed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // A wobbly ring; large wobbles make some of them cross.
    const int n = 8 + int(rnd() * 60);
    const float wobble = rnd() * 1.5f;
    std::vector<b2Vec2> v;
    for (int i = 0; i < n; ++i) {
      const float a = i * 2 * b2_pi / n + wobble * (rnd() - 0.5f), r = 5 + 4 * wobble * (rnd() - 0.5f);
      v.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const bool expected = simpleByEveryPair(v);
    ASSERT_EQ(phago::isSimplePolygon(v.data(), v.size()), expected) << "trial " << trial;
    (expected ? simple : crossed)++;
  }
  EXPECT_GT(simple, 50);
  EXPECT_GT(crossed, 50);
}

TEST(PolygonBands, AgreesWithPointInPolygonOnRandomOutlinesTheirVerticesAndEdges) {
  uint32_t s = 777;
  auto rnd = [&] { return float((s = s * 1664525u + 1013904223u) >> 8) / 16777216.0f; };
  phago::PolygonBands bands; // reused across outlines, as a cell's is across steps
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 3 + int(rnd() * 80);
    const float wobble = rnd() * 1.5f;
    std::vector<b2Vec2> v;
    for (int i = 0; i < n; ++i) {
      const float a = i * 2 * b2_pi / n + wobble * (rnd() - 0.5f), r = 5 + 4 * wobble * (rnd() - 0.5f);
      // Every fifth outline on a coarse grid: horizontal edges, shared heights, points on vertices.
      b2Vec2 p(r * std::cos(a), r * std::sin(a));
      if (trial % 5 == 0) p.Set(std::round(p.x), std::round(p.y));
      v.push_back(p);
    }
    bands.build(v.data(), v.size());
    std::vector<b2Vec2> probes;
    for (int k = 0; k < 200; ++k) probes.emplace_back(12 * (rnd() - 0.5f) * 2, 12 * (rnd() - 0.5f) * 2);
    for (int i = 0; i < n; ++i) {
      const b2Vec2 a = v[size_t(i)], b = v[size_t((i + 1) % n)];
      probes.push_back(a);
      probes.push_back(0.5f * (a + b));
      probes.push_back(b2Vec2(a.x + 0.25f, a.y)); // on a vertex's height, the half-open rule
    }
    for (const b2Vec2 p : probes) {
      const bool expected = phago::pointInPolygon(v.data(), v.size(), p);
      ASSERT_EQ(bands.contains(p), expected) << "trial " << trial << " at " << p.x << "," << p.y;
      (expected ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 10000);
  EXPECT_GT(outside, 10000);
  // Degenerate input answers as the plain test does.
  const std::vector<b2Vec2> flat = {{0, 0}, {1, 0}, {2, 0}};
  bands.build(flat.data(), flat.size());
  EXPECT_EQ(bands.contains({1, 0}), phago::pointInPolygon(flat.data(), flat.size(), {1, 0}));
  EXPECT_FALSE(bands.contains({1, 1}));
  const float nan = std::nanf("");
  const std::vector<b2Vec2> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  bands.build(square.data(), square.size());
  EXPECT_FALSE(bands.contains({nan, 0.5f}));
  EXPECT_FALSE(bands.contains({0.5f, nan}));
  const std::vector<b2Vec2> broken = {{0, 0}, {1, 0}, {nan, 1}, {0, 1}};
  bands.build(broken.data(), broken.size());
  EXPECT_EQ(bands.contains({0.5f, 0.5f}), phago::pointInPolygon(broken.data(), broken.size(), {0.5f, 0.5f}));
}
