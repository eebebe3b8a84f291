#include "geometry/EnclosedSites.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace mps::geometry {

namespace {

// Products of two snapped coordinates (up to 2^56 each); __extension__ as -Wpedantic
// knows no 128-bit integers.
__extension__ typedef __int128 Wide;

// xy in units of l0 / 2^24 from the lattice origin, where the centre (i + 1/2) l0 of
// column i is (2 i + 1) 2^23.
constexpr double unitsPerCell = 16777216.0;
constexpr std::int64_t halfCell = 8388608;

struct PlanePoint {
    std::int64_t x = 0;
    std::int64_t y = 0;
};

// Twice the signed area of the triangle a, b, p: positive when p lies left of a -> b.
Wide orientation(const PlanePoint& a, const PlanePoint& b, const PlanePoint& p)
{
    return Wide(b.x - a.x) * (p.y - a.y) - Wide(b.y - a.y) * (p.x - a.x);
}

// The sign of orientation(a, b, p) for p moved by (e, e^2), e -> 0+, given its value
// unmoved: never zero for a != b, and flipped when a and b swap, so the two triangles that
// share an edge agree on which side of it a column through the edge passes.
int movedSign(Wide value, const PlanePoint& a, const PlanePoint& b)
{
    if (value != 0) {
        return value > 0 ? 1 : -1;
    }
    if (a.y != b.y) {
        return a.y > b.y ? 1 : -1;
    }
    return b.x > a.x ? 1 : -1;
}

// floor(a / b) for b > 0.
std::int64_t floorDivide(std::int64_t a, std::int64_t b)
{
    return a / b - (a % b != 0 && a < 0);
}

// The columns whose centres (2 i + 1) 2^23 lie in [low, high].
std::int64_t firstColumn(std::int64_t low)
{
    return floorDivide(low + halfCell - 1, 2 * halfCell);
}
std::int64_t lastColumn(std::int64_t high)
{
    return floorDivide(high - halfCell, 2 * halfCell);
}

struct Crossing {
    std::int32_t i = 0;
    std::int32_t j = 0;
    scalar z = 0;
};

// Every crossing of the moved columns with one triangle whose snapped corners are a, b, c.
void addCrossings(const PlanePoint& a, const PlanePoint& b, const PlanePoint& c, const Vector& z,
                  std::vector<Crossing>& crossings)
{
    const Wide area = orientation(a, b, c);
    if (area == 0) {
        return;  // seen edge-on from the columns: a moved column misses it
    }
    const int turn = area > 0 ? 1 : -1;
    for (auto j = firstColumn(std::min({a.y, b.y, c.y})); j <= lastColumn(std::max({a.y, b.y, c.y})); ++j) {
        for (auto i = firstColumn(std::min({a.x, b.x, c.x})); i <= lastColumn(std::max({a.x, b.x, c.x})); ++i) {
            const PlanePoint centre{(2 * i + 1) * halfCell, (2 * j + 1) * halfCell};
            // Each corner's barycentric weight, times the area.
            const Wide weightA = orientation(b, c, centre);
            const Wide weightB = orientation(c, a, centre);
            const Wide weightC = orientation(a, b, centre);
            if (movedSign(weightA, b, c) == turn && movedSign(weightB, c, a) == turn &&
                movedSign(weightC, a, b) == turn) {
                const scalar height = (scalar(weightA) * z[0] + scalar(weightB) * z[1] + scalar(weightC) * z[2]) /
                                      scalar(area);
                crossings.push_back({static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), height});
            }
        }
    }
}

} // namespace

std::vector<LatticeIndex> enclosedSites(const TriangleSurface& surface, const Lattice& lattice)
{
    std::vector<PlanePoint> snapped;
    snapped.reserve(surface.points.size());
    for (const Vector& point : surface.points) {
        const Vector cells = (point - lattice.origin()) / lattice.l0();
        snapped.push_back({std::llround(cells.x() * unitsPerCell), std::llround(cells.y() * unitsPerCell)});
    }
    std::vector<Crossing> crossings;
    for (const auto& triangle : surface.triangles) {
        const Vector z(surface.points[triangle[0]].z(), surface.points[triangle[1]].z(),
                       surface.points[triangle[2]].z());
        addCrossings(snapped[triangle[0]], snapped[triangle[1]], snapped[triangle[2]], z, crossings);
    }
    std::sort(crossings.begin(), crossings.end(), [](const Crossing& p, const Crossing& q) {
        return std::tie(p.j, p.i, p.z) < std::tie(q.j, q.i, q.z);
    });

    // Up each column the sites between the first and second crossing, the third and fourth, ...
    std::vector<LatticeIndex> sites;
    for (auto first = crossings.begin(); first != crossings.end();) {
        const auto end = std::find_if(first, crossings.end(),
                                      [&](const Crossing& c) { return c.i != first->i || c.j != first->j; });
        assert((end - first) % 2 == 0);  // a closed surface is crossed in and out
        for (auto in = first; in != end; in += 2) {
            const IndexRange range = lattice.inside(2, in->z, std::next(in)->z);
            for (auto k = range.first; k <= range.last; ++k) {
                sites.push_back({in->i, in->j, k});
            }
        }
        first = end;
    }
    return sites;
}

} // namespace mps::geometry
