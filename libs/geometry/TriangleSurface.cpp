#include "geometry/TriangleSurface.hpp"

#include "core/Error.hpp"
#include "core/VectorText.hpp"

#include <algorithm>
#include <unordered_map>

namespace mps::geometry {

namespace {

// How the triangles use one edge.
struct EdgeUse {
    std::uint32_t forward = 0;   // triangles that run along it from the lower point index
    std::uint32_t backward = 0;  // triangles that run the other way

    std::uint32_t users() const { return forward + backward; }
};

enum class EdgeFault { none, open, nonManifold, misoriented };

EdgeFault faultOf(const EdgeUse& use)
{
    if (use.users() == 1) {
        return EdgeFault::open;
    }
    if (use.users() > 2) {
        return EdgeFault::nonManifold;
    }
    return use.forward == 1 ? EdgeFault::none : EdgeFault::misoriented;
}

// The edge between two points, whichever way it is run: lower index in the high half.
std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

} // namespace

Bounds TriangleSurface::bounds() const
{
    Bounds box{points.front(), points.front()};
    for (const auto& point : points) {
        box.min = box.min.cwiseMin(point);
        box.max = box.max.cwiseMax(point);
    }
    return box;
}

void TriangleSurface::checkClosed(const std::string& description) const
{
    if (triangles.empty()) {
        throw Error(description + " holds no triangles");
    }
    std::unordered_map<std::uint64_t, EdgeUse> edges;
    for (const auto& triangle : triangles) {
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t from = triangle[corner];
            const std::uint32_t to = triangle[(corner + 1) % 3];
            EdgeUse& use = edges[edgeKey(from, to)];
            ++(from < to ? use.forward : use.backward);
        }
    }

    // Reports the faults of a kind by their number and the first such edge in the file.
    const auto report = [&](EdgeFault fault, const std::string& what, const std::string& after) {
        const auto count = std::count_if(edges.begin(), edges.end(),
                                         [&](const auto& edge) { return faultOf(edge.second) == fault; });
        if (count == 0) {
            return;
        }
        for (const auto& triangle : triangles) {
            for (int corner = 0; corner < 3; ++corner) {
                const std::uint64_t key = edgeKey(triangle[corner], triangle[(corner + 1) % 3]);
                const EdgeUse& use = edges.at(key);
                if (faultOf(use) == fault) {
                    throw Error(description + what + std::to_string(count) + " edges" + after +
                                ", e.g. the edge from " + vectorText(points[key >> 32]) + " to " +
                                vectorText(points[key & 0xffffffffu]) + " (" + std::to_string(use.users()) +
                                (use.users() == 1 ? " triangle)" : " triangles)"));
                }
            }
        }
    };
    report(EdgeFault::open, " is not closed: ", " belong to one triangle only (the surface has a hole)");
    report(EdgeFault::nonManifold, " is not a manifold: ", " are shared by more than two triangles");
    report(EdgeFault::misoriented, " is inconsistently oriented (the corners of every triangle must turn the same "
                                   "way seen from outside): ",
           " are run in the same direction by both their triangles");
}

} // namespace mps::geometry
