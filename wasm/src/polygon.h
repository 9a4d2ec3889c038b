// Geometry of closed outlines given as vertex runs (chain body centres).
#pragma once
#include <Box2D/Box2D.h>
#include <cstddef>

namespace phago {

// Ray casting (thesis 3.1.3): a horizontal ray to +x crosses the outline an odd number of times
// iff the point is inside. Points exactly on an edge count as inside.
bool pointInPolygon(const b2Vec2* vertices, size_t count, b2Vec2 point);

// Signed area (positive for counter-clockwise) and area centroid of a simple polygon.
float polygonArea(const b2Vec2* vertices, size_t count);
b2Vec2 polygonCentroid(const b2Vec2* vertices, size_t count);

// True if no two non-adjacent edges of the closed outline cross or touch. A sweep over x: edges
// sorted by their left end, each tested only against those overlapping it in x, so an outline of
// short edges (a chain) costs about n log n. On failure `crossing` gets the two edges' first vertices.
bool isSimplePolygon(const b2Vec2* vertices, size_t count, size_t crossing[2] = nullptr);

} // namespace phago
