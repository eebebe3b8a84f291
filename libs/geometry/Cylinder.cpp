#include "geometry/Cylinder.hpp"

#include "geometry/Bounds.hpp"
#include "geometry/PointInput.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mps::geometry {

Cylinder::Cylinder(const std::string& name, const Dictionary& dict, const ShapeContext& context)
    : Shape(name, dict, context.dimension, {"point1", "point2", "centre", "radius", "fill", "layers"}),
      dimension_(context.dimension),
      radius_(dict.get<scalar>("radius")),
      fill_(dict, role(), "cylinder")
{
    if (!(radius_ > 0) || !std::isfinite(radius_)) {
        std::ostringstream message;
        message << "expected a positive radius, found " << radius_;
        throw dict.error("radius", message.str());
    }
    if (dimension_ == 2) {
        for (const char* keyword : {"point1", "point2"}) {
            if (dict.found(keyword)) {
                throw dict.error(keyword, "a 2D cylinder is a disc, its axis normal to the plane: give its "
                                          "centre (x y) and radius, not point1 and point2");
            }
        }
        point1_ = point2_ = readPoint(dict, "centre", dimension_);
        return;
    }
    if (dict.found("centre")) {
        throw dict.error("centre", "a 3D cylinder is given by its axis, point1 (x y z) to point2 (x y z), "
                                   "and radius; 'centre' is for the disc of a 2D case");
    }
    point1_ = readPoint(dict, "point1", dimension_);
    point2_ = readPoint(dict, "point2", dimension_);
    if (point1_ == point2_) {
        throw dict.error("point2", "point1 and point2 are the same point: the cylinder's axis has no length");
    }
}

Vector Cylinder::halfExtent() const
{
    if (dimension_ == 2) {
        return {radius_, radius_, 0};
    }
    // A circle of radius r normal to the unit axis a reaches r sqrt(1 - a_i^2) along axis i.
    const Vector axis = (point2_ - point1_).normalized();
    return radius_ * (Vector::Ones() - axis.cwiseAbs2()).cwiseMax(0).cwiseSqrt();
}

Vector Cylinder::lowerCorner() const
{
    return point1_.cwiseMin(point2_) - halfExtent();
}

scalar Cylinder::depth(const Vector& point) const
{
    const Vector offset = point - point1_;
    if (dimension_ == 2) {
        return radius_ - offset.norm();
    }
    const Vector axis = point2_ - point1_;
    const scalar length = axis.norm();
    const scalar along = offset.dot(axis) / length;
    const scalar radial = (offset - along / length * axis).norm();
    return std::min({radius_ - radial, along, length - along});
}

std::vector<LatticeSite> Cylinder::sites(const Lattice& lattice) const
{
    const Vector half = halfExtent();
    const auto ranges = sitesInside(lattice, {point1_.cwiseMin(point2_) - half, point1_.cwiseMax(point2_) + half});
    std::vector<LatticeSite> sites;
    for (auto k = ranges[2].first; k <= ranges[2].last; ++k) {
        for (auto j = ranges[1].first; j <= ranges[1].last; ++j) {
            for (auto i = ranges[0].first; i <= ranges[0].last; ++i) {
                const LatticeIndex index{i, j, k};
                if (const auto type = fill_.typeAt(depth(lattice.centre(index)), lattice, filledType())) {
                    sites.push_back({index, *type});
                }
            }
        }
    }
    return sites;
}

} // namespace mps::geometry
