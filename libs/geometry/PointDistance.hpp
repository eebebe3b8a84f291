#pragma once
// Description
//     The distance from a point to a segment and to a triangle, in 2D (z = 0) and 3D alike:
//     the outlines of polygons and the facets of STL surfaces.

#include "core/Types.hpp"

namespace mps::geometry {

// To the segment a-b, a != b.
scalar distanceToSegment(const Vector& point, const Vector& a, const Vector& b);

// To the triangle a-b-c (its interior and edges), whose corners are distinct.
scalar distanceToTriangle(const Vector& point, const Vector& a, const Vector& b, const Vector& c);

} // namespace mps::geometry
