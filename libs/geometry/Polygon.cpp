#include "geometry/Polygon.hpp"

#include "geometry/PointDistance.hpp"
#include "geometry/PointInput.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mps::geometry {

namespace {

scalar cross(const Vector& a, const Vector& b, const Vector& c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// `point` on the segment a-b, given that the three are collinear.
bool withinSegment(const Vector& a, const Vector& b, const Vector& point)
{
    return std::min(a.x(), b.x()) <= point.x() && point.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= point.y() && point.y() <= std::max(a.y(), b.y());
}

// Whether segments a-b and c-d cross or touch.
bool segmentsMeet(const Vector& a, const Vector& b, const Vector& c, const Vector& d)
{
    const scalar abc = cross(a, b, c);
    const scalar abd = cross(a, b, d);
    const scalar cda = cross(c, d, a);
    const scalar cdb = cross(c, d, b);
    if (((abc > 0 && abd < 0) || (abc < 0 && abd > 0)) && ((cda > 0 && cdb < 0) || (cda < 0 && cdb > 0))) {
        return true;
    }
    return (abc == 0 && withinSegment(a, b, c)) || (abd == 0 && withinSegment(a, b, d)) ||
           (cda == 0 && withinSegment(c, d, a)) || (cdb == 0 && withinSegment(c, d, b));
}

std::string pointName(std::size_t i)
{
    return "point " + std::to_string(i + 1);
}

} // namespace

Polygon::Polygon(const std::string& name, const Dictionary& dict, const ShapeContext& context)
    : Shape(name, dict, context.dimension, {"points", "fill", "layers"}), fill_(dict, role(), "polygon")
{
    if (context.dimension != 2) {
        throw dict.error("type", "polygon shapes are 2D only, but the case has dimension " +
                                     std::to_string(context.dimension));
    }
    points_ = readPointList(dict, "points");
    if (points_.size() > 1 && points_.front() == points_.back()) {
        points_.pop_back();
    }
    checkOutline(dict);
}

void Polygon::checkOutline(const Dictionary& dict) const
{
    const std::size_t n = points_.size();
    if (n < 3) {
        throw dict.error("points", "a polygon needs at least 3 points, found " + std::to_string(n));
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (points_[i] == points_[(i + 1) % n]) {
            throw dict.error("points", pointName(i) + " and " + pointName((i + 1) % n) +
                                           " are the same: the outline has an edge of zero length");
        }
    }
    scalar extent = 0;
    for (const auto& point : points_) {
        extent = std::max(extent, (point - points_.front()).norm());
    }
    if (std::abs(doubleSignedArea()) <= 1e-12 * extent * extent) {
        throw dict.error("points", "the outline encloses no area (its points lie on one line)");
    }
    // Non-adjacent edges must not meet; adjacent ones only at their shared point, so they
    // must not fold back onto each other.
    for (std::size_t i = 0; i < n; ++i) {
        const Vector& a = points_[i];
        const Vector& b = points_[(i + 1) % n];
        const Vector& next = points_[(i + 2) % n];
        if (cross(a, b, next) == 0 && (b - a).dot(next - b) < 0) {
            throw dict.error("points", "the outline folds back on itself at " + pointName((i + 1) % n));
        }
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1) {
                continue;  // the closing edge is adjacent to the first
            }
            if (segmentsMeet(a, b, points_[j], points_[(j + 1) % n])) {
                throw dict.error("points", "the outline crosses itself: the edge from " + pointName(i) +
                                               " to " + pointName((i + 1) % n) + " meets the edge from " +
                                               pointName(j) + " to " + pointName((j + 1) % n));
            }
        }
    }
}

Vector Polygon::lowerCorner() const
{
    Vector corner = points_.front();
    for (const auto& point : points_) {
        corner = corner.cwiseMin(point);
    }
    return corner;
}

scalar Polygon::doubleSignedArea() const
{
    scalar area = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const Vector& a = points_[i];
        const Vector& b = points_[(i + 1) % points_.size()];
        area += a.x() * b.y() - b.x() * a.y();
    }
    return area;
}

scalar Polygon::distanceToOutline(const Vector& point) const
{
    scalar distance = std::numeric_limits<scalar>::max();
    for (std::size_t i = 0; i < points_.size(); ++i) {
        distance = std::min(distance, distanceToSegment(point, points_[i], points_[(i + 1) % points_.size()]));
    }
    return distance;
}

bool Polygon::encloses(const Vector& point) const
{
    bool inside = false;
    for (std::size_t i = 0, j = points_.size() - 1; i < points_.size(); j = i++) {
        const Vector& a = points_[i];
        const Vector& b = points_[j];
        if ((a.y() > point.y()) != (b.y() > point.y()) &&
            point.x() < a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
            inside = !inside;
        }
    }
    return inside;
}

std::vector<LatticeSite> Polygon::sites(const Lattice& lattice) const
{
    Vector upper = points_.front();
    for (const auto& point : points_) {
        upper = upper.cwiseMax(point);
    }
    const Vector lower = lowerCorner();
    const IndexRange rows = lattice.inside(1, lower.y(), upper.y());
    const IndexRange columns = lattice.inside(0, lower.x(), upper.x());

    std::vector<LatticeSite> sites;
    for (auto j = rows.first; j <= rows.last; ++j) {
        for (auto i = columns.first; i <= columns.last; ++i) {
            const LatticeIndex index{i, j, 0};
            const Vector centre = lattice.centre(index);
            const scalar depth = encloses(centre) ? distanceToOutline(centre) : 0;
            if (const auto type = fill_.typeAt(depth, lattice, filledType())) {
                sites.push_back({index, *type});
            }
        }
    }
    return sites;
}

} // namespace mps::geometry
