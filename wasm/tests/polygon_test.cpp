#include <gtest/gtest.h>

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
