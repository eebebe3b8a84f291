#pragma once
// Description
//     A triangulated surface: points, and triangles of three distinct point indices, as an
//     STL file describes a solid once the corners its facets share are merged
//     (StlFile.hpp). It bounds a solid when it is closed and consistently oriented: every
//     edge is shared by exactly two triangles, which run along it in opposite directions
//     (so all triangles turn the same way seen from outside).

#include "core/Bounds.hpp"
#include "core/Types.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mps::geometry {

struct TriangleSurface {
    std::vector<Vector> points;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    // The points' bounding box.
    Bounds bounds() const;

    // Throws an Error "<description> holds no triangles", "... is not closed: ...", "... is
    // not a manifold: ..." or "... is inconsistently oriented: ..." naming how many edges
    // are at fault and one of them.
    void checkClosed(const std::string& description) const;
};

} // namespace mps::geometry
