#include "geometry/SurfaceDistance.hpp"

#include "geometry/PointDistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mps::geometry {

namespace {

// Cubes per axis at most, so that a key packs three cube indices in 21 bits each.
constexpr scalar maxCubes = 1 << 20;

} // namespace

SurfaceDistance::SurfaceDistance(const TriangleSurface& surface, scalar reach)
    : surface_(surface), reach_(reach)
{
    const Bounds bounds = surface.bounds();
    corner_ = bounds.min - Vector::Constant(reach);
    const Vector size = bounds.max - bounds.min + Vector::Constant(2 * reach);
    cubeSize_ = std::max(reach, size.maxCoeff() / maxCubes);
    extent_ = size / cubeSize_;

    for (std::uint32_t t = 0; t < surface.triangles.size(); ++t) {
        const auto& triangle = surface.triangles[t];
        Vector low = surface.points[triangle[0]];
        Vector high = low;
        for (const auto corner : triangle) {
            low = low.cwiseMin(surface.points[corner]);
            high = high.cwiseMax(surface.points[corner]);
        }
        // Grown by the reach, clamped to the grid against round-off at its faces.
        const Vector grown = Vector::Constant(reach / cubeSize_);
        const Vector first = ((low - corner_) / cubeSize_ - grown).cwiseMax(0).array().floor();
        const Vector last = ((high - corner_) / cubeSize_ + grown).cwiseMin(extent_).array().floor();
        for (scalar k = first.z(); k <= last.z(); ++k) {
            for (scalar j = first.y(); j <= last.y(); ++j) {
                for (scalar i = first.x(); i <= last.x(); ++i) {
                    cubes_[cubeKey(Vector(i, j, k))].push_back(t);
                }
            }
        }
    }
}

std::uint64_t SurfaceDistance::cubeKey(const Vector& cubes) const
{
    return static_cast<std::uint64_t>(cubes.x()) | static_cast<std::uint64_t>(cubes.y()) << 21 |
           static_cast<std::uint64_t>(cubes.z()) << 42;
}

scalar SurfaceDistance::operator()(const Vector& point) const
{
    constexpr scalar far = std::numeric_limits<scalar>::infinity();
    const Vector cubes = ((point - corner_) / cubeSize_).array().floor();
    if ((cubes.array() < 0).any() || (cubes.array() > extent_.array()).any()) {
        return far;
    }
    const auto found = cubes_.find(cubeKey(cubes));
    if (found == cubes_.end()) {
        return far;
    }
    scalar nearest = far;
    for (const auto t : found->second) {
        const auto& corners = surface_.triangles[t];
        const auto& points = surface_.points;
        nearest =
            std::min(nearest, distanceToTriangle(point, points[corners[0]], points[corners[1]], points[corners[2]]));
    }
    return nearest < reach_ ? nearest : far;
}

} // namespace mps::geometry
