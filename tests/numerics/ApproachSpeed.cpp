// The fastest approach of two neighbours, against the pairs' closing speeds worked out by
// hand, on a lattice whose velocities set one pair closing fastest.

#include "LatticeHelpers.hpp"

#include "numerics/solver/ApproachSpeed.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace mps;
using namespace mps::numerics;

namespace {

constexpr scalar l0 = 0.01;
constexpr scalar radius = 2.1 * l0;

} // namespace

TEST_CASE("two fronts meeting head-on approach at twice their speed", "[approachSpeed]")
{
    // Two columns of fluid at x = 0 and l0 moving towards each other at 2 m/s, and a
    // faster pair further apart than the radius, which does not count.
    std::vector<Vector> x = test::squareLattice(2, 3, l0);
    std::vector<Vector> u;
    for (const Vector& position : x) {
        u.emplace_back(position.x() < 0.5 * l0 ? 2.0 : -2.0, 0.0, 0.0);
    }
    x.emplace_back(0.0, 10 * l0, 0);
    u.emplace_back(5.0, 0.0, 0.0);
    x.emplace_back(2.2 * l0, 10 * l0, 0);
    u.emplace_back(-5.0, 0.0, 0.0);
    const NeighbourList list = test::bruteForceNeighbours(x, 3 * l0);
    const auto fluid = test::allOf(x.size());
    CHECK(maxApproachSpeed(list, x, u, fluid, radius) == Approx(4.0));

    // Reversed, every pair separates: nothing approaches.
    for (Vector& velocity : u) {
        velocity = -velocity;
    }
    CHECK(maxApproachSpeed(list, x, u, fluid, radius) == 0);
}

TEST_CASE("the approach of an oblique pair is its closing speed along the line of centres",
          "[approachSpeed]")
{
    // The second particle sits diagonally above the first, which moves at 3 m/s along
    // x: it closes in at 3 cos 45 degrees.
    const std::vector<Vector> x{Vector(0, 0, 0), Vector(l0, l0, 0), Vector(-l0, 0, 0)};
    const std::vector<Vector> u{Vector(3, 0, 0), Vector(0, 0, 0), Vector(0, 0, 0)};
    const NeighbourList list = test::bruteForceNeighbours(x, 3 * l0);
    const std::vector<std::uint8_t> allFluid{1, 1, 1};
    CHECK(maxApproachSpeed(list, x, u, allFluid, radius) == Approx(3 * std::sqrt(0.5)));

    // A wall particle running into the first at 9 m/s counts from the fluid's row; once
    // the first is not fluid either, only the second's row counts, and the wall is
    // beyond its radius (sqrt 5 l0).
    const std::vector<Vector> wallMoves{Vector(0, 0, 0), Vector(0, 0, 0), Vector(9, 0, 0)};
    const std::vector<std::uint8_t> lastIsWall{1, 1, 0};
    CHECK(maxApproachSpeed(list, x, wallMoves, lastIsWall, radius) == Approx(9.0));
    const std::vector<std::uint8_t> secondOnly{0, 1, 0};
    CHECK(maxApproachSpeed(list, x, wallMoves, secondOnly, radius) == 0);
}

TEST_CASE("on the threads, the fastest approach is found wherever it is", "[approachSpeed]")
{
    // 3600 particles at rest, above the size that runs on the threads, with one pair
    // closing at 7 m/s placed in the first, the middle or the last rows.
    const std::vector<Vector> x = test::squareLattice(60, 60, l0);
    const NeighbourList list = test::bruteForceNeighbours(x, 3 * l0);
    const auto fluid = test::allOf(x.size());
    for (const std::size_t first : {std::size_t(0), x.size() / 2, x.size() - 2}) {
        CAPTURE(first);
        std::vector<Vector> u(x.size(), Vector::Zero());
        u[first] = Vector(3.5, 0, 0);
        u[first + 1] = Vector(-3.5, 0, 0);
        CHECK(maxApproachSpeed(list, x, u, fluid, radius) == Approx(7.0));
    }
}
