#include "geometry/PointDistance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mps::geometry {

scalar distanceToSegment(const Vector& point, const Vector& a, const Vector& b)
{
    const Vector edge = b - a;
    const scalar along = std::clamp((point - a).dot(edge) / edge.squaredNorm(), scalar(0), scalar(1));
    return (point - (a + along * edge)).norm();
}

scalar distanceToTriangle(const Vector& point, const Vector& a, const Vector& b, const Vector& c)
{
    const Vector normal = (b - a).cross(c - a);
    const scalar doubleAreaSquared = normal.squaredNorm();
    if (doubleAreaSquared > 0) {
        // The point's projection onto the plane is the nearest point when it lies on the
        // inner side of every edge; otherwise the nearest point is on an edge.
        const Vector projection = point - (point - a).dot(normal) / doubleAreaSquared * normal;
        const auto innerSide = [&](const Vector& from, const Vector& to) {
            return (to - from).cross(projection - from).dot(normal) >= 0;
        };
        if (innerSide(a, b) && innerSide(b, c) && innerSide(c, a)) {
            return (point - projection).norm();
        }
    }
    return std::min({distanceToSegment(point, a, b), distanceToSegment(point, b, c), distanceToSegment(point, c, a)});
}

} // namespace mps::geometry
