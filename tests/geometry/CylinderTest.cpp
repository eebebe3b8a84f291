// Particle counts of cylinders (3D) and discs (2D) against lattice counts made another
// way (the sites of each row of a disc from its chord) and against pi r^2 h / l0^3 within
// the lattice's boundary error.

#include "GenerateHelpers.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

using namespace mps;
using namespace mps::test;

namespace {

const double pi = 3.14159265358979323846;

// Lattice centres (i + 1/2) l0 (origin 0) strictly inside the circle of `radius` about
// (cx, cy), row by row: a row at height y holds the centres within its chord, |x - cx| <
// sqrt(r^2 - (y - cy)^2). The circle must keep clear of the centres, so that the
// lattice's tolerance plays no part.
std::size_t centresInsideCircle(double cx, double cy, double radius, double l0)
{
    std::size_t inside = 0;
    const long rows = std::lround((cy + radius) / l0) + 2;
    for (long j = std::lround((cy - radius) / l0) - 2; j <= rows; ++j) {
        const double dy = (j + 0.5) * l0 - cy;
        if (std::abs(dy) >= radius) {
            continue;
        }
        const double halfChord = std::sqrt(radius * radius - dy * dy);
        // Centres x = (m + 1/2) l0 with cx - w < x < cx + w.
        const double low = (cx - halfChord) / l0 - 0.5;
        const double high = (cx + halfChord) / l0 - 0.5;
        REQUIRE(std::abs(low - std::round(low)) > 1e-3);
        REQUIRE(std::abs(high - std::round(high)) > 1e-3);
        inside += static_cast<std::size_t>(std::max(0.0, std::floor(high) - std::floor(low)));
    }
    return inside;
}

// The lattice's boundary error, bounded by areas: the cells (l0 squares about their
// centres) of the centres inside a disc lie within the disc grown by a cell, of area
// pi r^2 + 4 l0 r + l0^2 (Steiner: the square's perimeter times r plus its area), and
// every point of the disc of radius r - l0/sqrt(2) (half a cell's diagonal less) lies in
// the cell of a centre inside. So pi (r - l0/sqrt(2))^2 <= N l0^2 <= pi r^2 + 4 l0 r + l0^2.
void checkDiscCount(std::size_t count, double radius, double l0)
{
    const double shrunk = radius - l0 / std::sqrt(2.0);
    CHECK(count * l0 * l0 >= pi * shrunk * shrunk);
    CHECK(count * l0 * l0 <= pi * radius * radius + 4 * l0 * radius + l0 * l0);
}

std::string point(double x, double y, double z)
{
    std::ostringstream text;
    text.precision(17);
    text << '(' << x << ' ' << y << ' ' << z << ')';
    return text.str();
}

const std::string origin = "origin (0 0 0);\n";

} // namespace

TEST_CASE("a 2D cylinder is a disc", "[geometry][cylinder]")
{
    const double l0 = 0.01;
    const double radius = 0.1234;
    const auto particles = generate(generateDict(l0, 2,
        "drop { type cylinder; role fluid; centre (0.503 0.417); radius 0.1234; U (0 -1); }\n", origin));
    const std::size_t expected = centresInsideCircle(0.503, 0.417, radius, l0);
    CHECK(particles.fields.size() == expected);
    CHECK(count(particles, ParticleType::fluid) == expected);
    CHECK(particles.fields.U().front() == Vector(0, -1, 0));
    checkDiscCount(particles.fields.size(), radius, l0);

    SECTION("its bounding box's lower corner is the default lattice origin")
    {
        const auto first = generate(generateDict(l0, 2,
            "drop { type cylinder; role wall; centre (0.503 0.417); radius 0.1234; }\n"));
        CHECK(first.lattice.origin().x() == Approx(0.503 - radius));
        CHECK(first.lattice.origin().y() == Approx(0.417 - radius));
    }
}

TEST_CASE("an axis-aligned cylinder is its disc in every layer", "[geometry][cylinder]")
{
    const double l0 = 0.01;
    const double radius = 0.1234;
    // The end caps on cell faces, 20 layers apart; the axis along z, then x, then y.
    const std::size_t expected = 20 * centresInsideCircle(0.503, 0.417, radius, l0);
    const std::vector<std::pair<std::string, std::string>> axes = {
        {point(0.503, 0.417, 0.1), point(0.503, 0.417, 0.3)},
        {point(0.3, 0.503, 0.417), point(0.1, 0.503, 0.417)},
        {point(0.417, 0.1, 0.503), point(0.417, 0.3, 0.503)},
    };
    for (const auto& [point1, point2] : axes) {
        INFO(point1 << " to " << point2);
        const auto particles = generate(generateDict(l0, 3,
            "pillar { type cylinder; role wall; point1 " + point1 + "; point2 " + point2 + "; radius 0.1234; }\n",
            origin));
        CHECK(particles.fields.size() == expected);
        CHECK(count(particles, ParticleType::wall) == expected);
        checkDiscCount(particles.fields.size() / 20, radius, l0);
    }
}

TEST_CASE("a slanted cylinder holds the centres within its radius and between its caps", "[geometry][cylinder]")
{
    const double l0 = 0.01;
    const Vector point1(0.1, 0.12, 0.13);
    const Vector point2(0.31, 0.43, 0.52);
    const double radius = 0.0637;
    const auto particles = generate(generateDict(l0, 3,
        "slant { type cylinder; role fluid; point1 " + point(point1.x(), point1.y(), point1.z()) + "; point2 " +
            point(point2.x(), point2.y(), point2.z()) + "; radius 0.0637; }\n"));

    // The bounding box from points on the cap circles: its lower corner is the origin.
    const Vector axis = (point2 - point1).normalized();
    const Vector u = axis.unitOrthogonal();
    const Vector v = axis.cross(u);
    Vector lowest = point1;
    for (int k = 0; k < 100000; ++k) {
        const double angle = 2 * pi * k / 100000;
        const Vector rim = radius * (std::cos(angle) * u + std::sin(angle) * v);
        lowest = lowest.cwiseMin(point1 + rim).cwiseMin(point2 + rim);
    }
    CHECK((particles.lattice.origin() - lowest).norm() < 1e-6 * radius);

    // Every centre of a box well around the cylinder, by its distance to the axis line
    // (a cross product) and its position along the axis.
    std::size_t expected = 0;
    const Lattice& lattice = particles.lattice;
    const double length = (point2 - point1).norm();
    for (int k = -10; k < 70; ++k) {
        for (int j = -10; j < 70; ++j) {
            for (int i = -10; i < 70; ++i) {
                const Vector centre = lattice.centre({i, j, k});
                const double fromAxis = (centre - point1).cross(axis).norm();
                const double along = (centre - point1).dot(axis);
                expected += fromAxis < radius && along > 0 && along < length;
            }
        }
    }
    CHECK(count(particles, ParticleType::fluid) == expected);

    // The boundary error in 3D: the cells of the centres inside lie within the cylinder
    // grown by half a cell's diagonal s = sqrt(3)/2 l0 (radius r + s, length h + 2 s), and
    // the cylinder shrunk by s lies in the cells of centres inside.
    const double s = std::sqrt(3.0) / 2 * l0;
    const double volume = particles.fields.size() * l0 * l0 * l0;
    CHECK(volume <= pi * (radius + s) * (radius + s) * (length + 2 * s));
    CHECK(volume >= pi * (radius - s) * (radius - s) * (length - 2 * s));
}

TEST_CASE("an unfilled cylinder is a band inside its curved surface and end caps", "[geometry][cylinder]")
{
    const double l0 = 0.01;
    const double radius = 0.1234;
    // Disc rings by depth below the circle: less than l0 (the curved wall), l0 to 2 l0
    // (its dummy layer), deeper (the core, walled by the end caps only).
    const std::size_t disc = centresInsideCircle(0.503, 0.417, radius, l0);
    const std::size_t belowWall = centresInsideCircle(0.503, 0.417, radius - l0, l0);
    const std::size_t core = centresInsideCircle(0.503, 0.417, radius - 2 * l0, l0);

    SECTION("3D: 20 layers between the caps")
    {
        const auto particles = generate(generateDict(l0, 3,
            "shell { type cylinder; role wall; fill no; layers 2; point1 (0.503 0.417 0.1); "
            "point2 (0.503 0.417 0.3); radius 0.1234; }\n",
            origin));
        const std::size_t layers = 20;
        // The ring under the circle is wall through every layer; inside it the caps' first
        // layers (2 of them) are wall; the second ring is dummy between the caps, and the
        // core dummy in the caps' second layers.
        CHECK(count(particles, ParticleType::wall) == (disc - belowWall) * layers + belowWall * 2);
        CHECK(count(particles, ParticleType::dummy) == (belowWall - core) * (layers - 2) + core * 2);
        CHECK(particles.fields.size() == count(particles, ParticleType::wall) + count(particles, ParticleType::dummy));
    }
    SECTION("2D: a ring")
    {
        const auto particles = generate(generateDict(l0, 2,
            "ring { type cylinder; role wall; fill no; layers 2; centre (0.503 0.417); radius 0.1234; }\n", origin));
        CHECK(count(particles, ParticleType::wall) == disc - belowWall);
        CHECK(count(particles, ParticleType::dummy) == belowWall - core);
        CHECK(particles.fields.size() == disc - core);
    }
}
