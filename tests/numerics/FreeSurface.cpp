// Free-surface detection on a block of particles in vacuum: both tests flag exactly the
// outer ring.

#include "LatticeHelpers.hpp"

#include "numerics/freeSurface/FreeSurface.hpp"
#include "numerics/operators/Operators.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mps;
using namespace mps::numerics;

namespace {

// A 12 x 12 block of particles in vacuum, its neighbours and number density.
struct Block {
    static constexpr int side = 12;
    std::vector<Vector> x = test::squareLattice(side, side, 0.01);
    KernelConstants kernel = KernelConstants::make(2, 0.01, {2.1, 2.1, 4.0});
    NeighbourList list = test::bruteForceNeighbours(x, kernel.maxRadius());
    std::vector<std::uint8_t> all = test::allOf(x.size());
    std::vector<scalar> n = numberDensityOf();

    std::vector<scalar> numberDensityOf() const
    {
        std::vector<scalar> result(x.size());
        numberDensity(list, kernel.reNumberDensity, all, result);
        return result;
    }
};

} // namespace

namespace {

// Both tests on a block of side^dimension particles in vacuum flag exactly its outer layer.
void checkOuterLayerFlagged(int dimension, int side)
{
    const scalar l0 = 0.01;
    const std::vector<Vector> x = dimension == 2 ? test::squareLattice(side, side, l0) : test::cubicLattice(side, l0);
    const KernelConstants kernel = KernelConstants::make(dimension, l0, {2.1, 2.1, dimension == 2 ? 4.0 : 2.1});
    const NeighbourList list = test::bruteForceNeighbours(x, kernel.maxRadius());
    const auto all = test::allOf(x.size());
    std::vector<scalar> n(x.size());
    numberDensity(list, kernel.reNumberDensity, all, n);
    const auto onFace = [&](scalar coordinate) { return coordinate < 0.5 * l0 || coordinate > (side - 1.5) * l0; };
    const std::size_t outerCount = static_cast<std::size_t>(std::pow(side, dimension) - std::pow(side - 2, dimension));

    for (const FreeSurfaceScheme scheme : {FreeSurfaceScheme::numberDensity, FreeSurfaceScheme::coveredCircle}) {
        FreeSurfaceSettings settings;
        settings.scheme = scheme;
        std::vector<std::uint8_t> flags(x.size());
        const std::size_t count = detectFreeSurface(settings, kernel, list, x, n, all, all, all, flags);
        INFO(dimension << "D, scheme " << freeSurfaceSchemes().nameOf(scheme));
        CHECK(count == outerCount);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const bool outer = onFace(x[i].x()) || onFace(x[i].y()) || (dimension == 3 && onFace(x[i].z()));
            wrong += bool(flags[i]) != outer;
        }
        CHECK(wrong == 0);
    }
}

} // namespace

TEST_CASE("free-surface detection flags exactly the outer rows of a block", "[freeSurface]")
{
    checkOuterLayerFlagged(2, 12);
}

TEST_CASE("the covered circle is uncovered by a neighbour farther than the cover radius",
          "[freeSurface]")
{
    const scalar l0 = 1;
    const KernelConstants kernel = KernelConstants::make(2, l0, {2.1, 2.1, 4.0});
    FreeSurfaceSettings settings;  // circle radius 1 l0, cover 0.75 l0
    settings.scheme = FreeSurfaceScheme::coveredCircle;
    // Particle 0 surrounded by a ring of 12 neighbours at distance 1: every circle point lies
    // within 2 sin(15 deg) = 0.52 of one of them, so it is covered.
    std::vector<Vector> x{Vector::Zero()};
    for (int k = 0; k < 12; ++k) {
        const scalar angle = k * 3.14159265358979 / 6;
        x.emplace_back(std::cos(angle), std::sin(angle), 0);
    }
    auto list = test::bruteForceNeighbours(x, kernel.maxRadius());
    std::vector<scalar> n(x.size(), kernel.n0);
    std::vector<std::uint8_t> candidates(x.size(), 0);
    candidates[0] = 1;
    std::vector<std::uint8_t> flags(x.size());
    CHECK(detectFreeSurface(settings, kernel, list, x, n, candidates, test::allOf(x.size()), test::allOf(x.size()), flags) == 0);
    // Without the neighbours at 60, 90 and 120 deg the point (0, 1) is 1.0 from the nearest.
    std::vector<std::uint8_t> cover = test::allOf(x.size());
    cover[3] = cover[4] = cover[5] = 0;
    CHECK(detectFreeSurface(settings, kernel, list, x, n, candidates, cover, test::allOf(x.size()), flags) == 1);
    CHECK(flags[0] == 1);
}

namespace {

// The covered-circle (sphere) test point by point, as the paper states it: particle i is
// interior when each of the circle's points (`directions`, unit vectors) lies within the
// cover radius of a neighbour.
bool uncoveredPointByPoint(std::size_t i, const std::vector<Vector>& x, const NeighbourList& list,
                           scalar radius, scalar cover, const std::vector<Vector>& directions)
{
    for (const Vector& u : directions) {
        const Vector point = x[i] + radius * u;
        bool covered = false;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1] && !covered; ++k) {
            covered = (x[list.indices[k]] - point).norm() <= cover;
        }
        if (!covered) {
            return true;
        }
    }
    return false;
}

std::vector<Vector> circlePoints(int points)
{
    std::vector<Vector> u;
    for (int m = 0; m < points; ++m) {
        const scalar angle = 2 * 3.14159265358979323846 * m / points;
        u.emplace_back(std::cos(angle), std::sin(angle), 0);
    }
    return u;
}

// A lattice (square or cubic) with a tenth of its particles removed and the rest moved by up
// to `disorder` l0, so that many particles are near the threshold: the covered test flags
// exactly the particles the point-by-point test does, and some but not all of them.
void checkAgainstPointByPoint(int dimension, int points, scalar disorder)
{
    const scalar l0 = 0.01;
    const KernelConstants kernel = KernelConstants::make(dimension, l0, {2.1, 2.1, dimension == 2 ? 4.0 : 2.1});
    const auto lattice = dimension == 2 ? test::squareLattice(16, 16, l0) : test::cubicLattice(9, l0);
    std::uint32_t state = (dimension == 2 ? 12345u : 777u) + static_cast<std::uint32_t>(points);
    auto random = [&] { state = state * 1664525u + 1013904223u; return (state >> 8) / 16777216.0 - 0.5; };
    std::vector<Vector> kept;
    for (const Vector& p : lattice) {
        if (random() > 0.4) {
            continue;
        }
        kept.push_back(p + disorder * l0 * Vector(random(), random(), dimension == 2 ? 0.0 : random()));
    }
    const NeighbourList list = test::bruteForceNeighbours(kept, kernel.maxRadius());
    FreeSurfaceSettings settings;
    settings.scheme = FreeSurfaceScheme::coveredCircle;
    settings.points = points;
    std::vector<scalar> n(kept.size(), kernel.n0);
    const auto all = test::allOf(kept.size());
    std::vector<std::uint8_t> flags(kept.size());
    detectFreeSurface(settings, kernel, list, kept, n, all, all, all, flags);
    const std::vector<Vector> directions = dimension == 2 ? circlePoints(points) : coveredSpherePoints(points);
    std::size_t disagreements = 0;
    std::size_t surface = 0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
        const bool expected = uncoveredPointByPoint(i, kept, list, settings.circleRadius * l0,
                                                    defaultCoverRadius(dimension) * l0, directions);
        disagreements += bool(flags[i]) != expected;
        surface += expected;
    }
    INFO(dimension << "D, " << points << " points, disorder " << disorder << ": " << surface << " of "
                   << kept.size() << " on the surface");
    CHECK(surface > 0);
    CHECK(surface < kept.size());
    CHECK(disagreements == 0);
}

} // namespace

TEST_CASE("the covered circle marks arcs exactly as the point-by-point test", "[freeSurface]")
{
    for (const int points : {360, 64, 100}) {
        for (const scalar disorder : {0.1, 0.3, 0.5}) {
            checkAgainstPointByPoint(2, points, disorder);
        }
    }
}

TEST_CASE("the neighbour count keeps a well-surrounded particle with a low n off the surface", "[freeSurface]")
{
    Block block;
    const int side = Block::side;
    auto& [x, kernel, list, all, n] = block;
    const std::size_t inside = 5 * side + 5;
    n[inside] = 0.9 * kernel.n0;  // a dip below beta n0, as in a disordered impact region

    FreeSurfaceSettings settings;
    settings.scheme = FreeSurfaceScheme::numberDensity;
    std::vector<std::uint8_t> flags(x.size());
    CHECK(detectFreeSurface(settings, kernel, list, x, n, all, all, all, flags) == std::size_t(4 * side - 4 + 1));
    CHECK(flags[inside]);

    // 85 % of the 28 neighbours a full lattice has within 3.1 l0: the dipped particle has all
    // 28; the outer ring at most 20 (a side's row), so it stays on the surface.
    settings.neighbours = 0.85;
    settings.neighbourRadius = 3.1;
    CHECK(detectFreeSurface(settings, kernel, list, x, n, all, all, all, flags) == std::size_t(4 * side - 4));
    CHECK_FALSE(flags[inside]);
    for (int a = 0; a < side; ++a) {
        CHECK(flags[a]);  // the bottom row
    }
    // A wall particle is kept only with a full neighbourhood: with one of the 28 neighbours
    // not counted, the dipped particle stays interior as fluid (27 of 28) but not as a wall.
    std::vector<std::uint8_t> fluid = all;
    fluid[inside] = 0;
    detectFreeSurface(settings, kernel, list, x, n, all, all, fluid, flags);
    CHECK_FALSE(flags[inside]);
    std::vector<std::uint8_t> counted = all;
    counted[inside + 1] = 0;
    detectFreeSurface(settings, kernel, list, x, n, all, counted, all, flags);
    CHECK_FALSE(flags[inside]);
    detectFreeSurface(settings, kernel, list, x, n, all, counted, fluid, flags);
    CHECK(flags[inside]);
    // The count reaches no further than the neighbour list.
    settings.neighbourRadius = 4.5;
    CHECK_THROWS_WITH(detectFreeSurface(settings, kernel, list, x, n, all, all, all, flags),
                      Catch::Contains("neighbourRadius must not exceed the largest support radius"));
}

TEST_CASE("with the neighbour count either test flags its own particles less those the count keeps",
          "[freeSurface]")
{
    // A square lattice with a tenth of its particles removed and the rest moved by up to
    // 0.3 l0; every other particle a wall particle. The count runs first and the test only
    // on the particles it does not keep, so the flags must be the test's alone, cleared
    // where a brute-force count finds enough neighbours (11 of 12 within 2.1 l0 for fluid,
    // all 12 for walls). With the covered circle the wall particles' test is the number
    // density's (the circle of a wall particle is covered by its own wall).
    const scalar l0 = 0.01;
    const KernelConstants kernel = KernelConstants::make(2, l0, {2.1, 2.1, 4.0});
    std::uint32_t state = 4242u;
    auto random = [&] { state = state * 1664525u + 1013904223u; return (state >> 8) / 16777216.0 - 0.5; };
    std::vector<Vector> x;
    for (const Vector& p : test::squareLattice(16, 16, l0)) {
        if (random() <= 0.4) {
            x.push_back(p + 0.3 * l0 * Vector(random(), random(), 0));
        }
    }
    const NeighbourList list = test::bruteForceNeighbours(x, kernel.maxRadius());
    const auto all = test::allOf(x.size());
    std::vector<std::uint8_t> fluid(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        fluid[i] = i % 2;
    }
    std::vector<scalar> n(x.size());
    numberDensity(list, kernel.reNumberDensity, all, n);
    for (const auto scheme : {FreeSurfaceScheme::numberDensity, FreeSurfaceScheme::coveredCircle}) {
        FreeSurfaceSettings settings;
        settings.scheme = scheme;
        std::vector<std::uint8_t> plain(x.size()), plainDensity(x.size());
        detectFreeSurface(settings, kernel, list, x, n, all, all, fluid, plain);
        FreeSurfaceSettings density;
        detectFreeSurface(density, kernel, list, x, n, all, all, fluid, plainDensity);
        settings.neighbours = 0.9;
        std::vector<std::uint8_t> flags(x.size());
        const std::size_t count = detectFreeSurface(settings, kernel, list, x, n, all, all, fluid, flags);
        std::size_t expectedCount = 0;
        std::size_t kept = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            int neighbours = 0;
            for (std::size_t j = 0; j < x.size(); ++j) {
                neighbours += j != i && (x[j] - x[i]).norm() < 2.1 * l0;
            }
            const bool tested = fluid[i] ? plain[i] : plainDensity[i];
            const bool expected = tested && neighbours < (fluid[i] ? 0.9 * 12 : 12);
            kept += tested && !expected;
            expectedCount += expected;
            CHECK(bool(flags[i]) == expected);
        }
        CHECK(count == expectedCount);
        CHECK(kept > 0);  // the count decided some particles
        CHECK(expectedCount > 0);
    }
}

TEST_CASE("in 3D both tests flag exactly the outer layer of a cube", "[freeSurface][3D]")
{
    checkOuterLayerFlagged(3, 8);
}

TEST_CASE("the covered sphere's points are spread evenly over the unit sphere", "[freeSurface][3D]")
{
    for (const int points : {100, 360, 1000}) {
        const std::vector<Vector> u = coveredSpherePoints(points);
        REQUIRE(u.size() == std::size_t(points));
        // Even spread: every point has a nearest neighbour at about the spacing sqrt(4 pi / N)
        // (the Fibonacci lattice's nearest distances lie within a factor of two of it), and
        // the points' mean is the centre.
        const scalar spacing = std::sqrt(4 * 3.14159265358979 / points);
        Vector mean = Vector::Zero();
        for (std::size_t a = 0; a < u.size(); ++a) {
            CHECK(u[a].norm() == Approx(1).epsilon(1e-12));
            scalar nearest = 10;
            for (std::size_t b = 0; b < u.size(); ++b) {
                nearest = b == a ? nearest : std::min(nearest, (u[a] - u[b]).norm());
            }
            CHECK(nearest > 0.5 * spacing);
            CHECK(nearest < 1.5 * spacing);
            mean += u[a];
        }
        CHECK(mean.norm() / points < 1e-3);
    }
}

TEST_CASE("the covered sphere marks caps exactly as the point-by-point test", "[freeSurface][3D]")
{
    for (const int points : {360, 64}) {
        for (const scalar disorder : {0.1, 0.3, 0.5}) {
            checkAgainstPointByPoint(3, points, disorder);
        }
    }
}
