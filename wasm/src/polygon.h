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

} // namespace phago
