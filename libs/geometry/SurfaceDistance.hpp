#pragma once
// Description
//     Distances from points to a triangulated surface, as far as a given reach: the
//     triangles are binned in cubes of the reach's size (or coarser for a large surface),
//     each in every cube its bounding box grown by the reach overlaps, so a point looks only
//     at the triangles of its own cube. For the depth of lattice sites below an STL
//     surface; the surface must outlive this.
//
// Usage
//     const SurfaceDistance distance(surface, 3 * l0);
//     const scalar d = distance(point);  // infinity when 3 l0 or more

#include "geometry/TriangleSurface.hpp"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mps::geometry {

class SurfaceDistance {
public:
    // `reach` > 0.
    SurfaceDistance(const TriangleSurface& surface, scalar reach);

    // The distance from `point` to the nearest triangle when less than the reach, else
    // infinity.
    scalar operator()(const Vector& point) const;

private:
    // The cube holding `point`'s coordinates (cube units from the grid's corner).
    std::uint64_t cubeKey(const Vector& cubes) const;

    const TriangleSurface& surface_;
    scalar reach_;
    Vector corner_;     // the surface's bounding box grown by the reach: the grid's lower corner
    Vector extent_;     // and its size, in cubes
    scalar cubeSize_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cubes_;  // triangle indices
};

} // namespace mps::geometry
