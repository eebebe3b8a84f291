// Particle counts of boxes, tanks and polygons against the lattice counts expected
// analytically (boxes and tanks) or counted independently (polygons).

#include "GenerateHelpers.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

using namespace mps;
using namespace mps::test;

TEST_CASE("a box holds one particle per lattice cell", "[geometry][box]")
{
    SECTION("2D fluid")
    {
        const auto particles = generate(generateDict(0.05, 2,
            "column { type box; role fluid; min (0.1 0.2); max (0.5 0.45 0); U (1 2); }\n"));
        CHECK(particles.fields.size() == cells(0.4, 0.05) * cells(0.25, 0.05));
        CHECK(count(particles, ParticleType::fluid) == 40);
        CHECK(particles.fields.U().front() == Vector(1, 2, 0));
        CHECK(particles.boundsMin.x() == Approx(0.125));
        CHECK(particles.boundsMax.y() == Approx(0.425));
    }
    SECTION("2D wall: all wall type")
    {
        const auto particles = generate(generateDict(0.05, 2,
            "block { type box; role wall; min (0 0 0); max (0.3 0.1 0); }\n"));
        CHECK(count(particles, ParticleType::wall) == cells(0.3, 0.05) * cells(0.1, 0.05));
        CHECK(particles.fields.size() == 12);
    }
    SECTION("3D")
    {
        const auto particles = generate(generateDict(0.1, 3,
            "cube { type box; role fluid; min (0 0 -0.2); max (0.4 0.3 0.3); }\n"));
        CHECK(count(particles, ParticleType::fluid) == 4 * 3 * 5);
        CHECK(particles.boundsMin.z() == Approx(-0.15));
    }
}

TEST_CASE("boxes off the lattice's cell faces are reported", "[geometry][box]")
{
    // Lattice origin (0 0) from the tank; the second box starts half a cell off.
    const auto particles = generate(generateDict(0.1, 2,
        "tank { type tank; role wall; min (0 0); max (1 1); layers 1; }\n"
        "aligned { type box; role fluid; min (0.2 0.1); max (0.5 0.4); }\n"
        "shifted { type box; role fluid; min (0.55 0.1); max (0.9 0.4); }\n"));
    CHECK(particles.unaligned == std::vector<std::string>{"shifted"});
    CHECK(count(particles, ParticleType::fluid, 1) == 9);
    // Centres at 0.55 (on the face of the box) are outside: 0.65, 0.75, 0.85 remain.
    CHECK(count(particles, ParticleType::fluid, 2) == 9);
}

namespace {

// Expected tank particles: the layers*walled cells around n inner cells per axis, and the
// first layer alone.
struct TankCount {
    std::size_t total = 0;
    std::size_t wall = 0;
};

TankCount expectedTank(const std::vector<std::size_t>& inner, const std::vector<std::array<bool, 2>>& walled,
                       std::size_t layers)
{
    std::size_t innerCells = 1;
    std::size_t outer = 1;
    std::size_t firstLayer = 1;
    for (std::size_t axis = 0; axis < inner.size(); ++axis) {
        const std::size_t sides = std::size_t(walled[axis][0]) + std::size_t(walled[axis][1]);
        innerCells *= inner[axis];
        outer *= inner[axis] + layers * sides;
        firstLayer *= inner[axis] + sides;
    }
    return {outer - innerCells, firstLayer - innerCells};
}

// Checks every particle against the inner box: it lies outside by (k - 1/2) l0 (Chebyshev,
// over the axes), k = 1..layers, and is wall type exactly for k = 1.
void checkLayers(const GeneratedParticles& particles, const Vector& min, const Vector& max, int dimension,
                 int layers, double l0)
{
    const auto& position = particles.fields.position();
    const auto& type = particles.fields.type();
    int deepest = 0;
    for (std::size_t i = 0; i < position.size(); ++i) {
        double outside = 0;
        for (int axis = 0; axis < dimension; ++axis) {
            outside = std::max({outside, min[axis] - position[i][axis], position[i][axis] - max[axis]});
        }
        const double layer = outside / l0 + 0.5;
        REQUIRE(layer == Approx(std::round(layer)).margin(1e-9));
        const int k = static_cast<int>(std::lround(layer));
        REQUIRE(k >= 1);
        REQUIRE(k <= layers);
        deepest = std::max(deepest, k);
        CHECK(type[i] == static_cast<label>(k == 1 ? ParticleType::wall : ParticleType::dummy));
    }
    CHECK(deepest == layers);
}

} // namespace

TEST_CASE("2D tanks: every layers and sides combination", "[geometry][tank]")
{
    const double l0 = 0.1;
    const Vector min(0.2, -0.3, 0);
    const Vector max(1.2, 0.5, 0);
    const std::vector<std::size_t> inner = {cells(1.0, l0), cells(0.8, l0)};
    const std::array<const char*, 4> names = {"left", "right", "bottom", "top"};
    const std::string corners = "min (0.2 -0.3); max (1.2 0.5); ";

    for (int layers = 1; layers <= 3; ++layers) {
        for (unsigned subset = 1; subset < 16; ++subset) {
            std::vector<std::array<bool, 2>> walled(2, {false, false});
            std::string sides;
            for (unsigned side = 0; side < 4; ++side) {
                if (subset & (1u << side)) {
                    walled[side / 2][side % 2] = true;
                    sides += std::string(" ") + names[side];
                }
            }
            INFO("layers " << layers << ", sides (" << sides << " )");
            const auto particles = generate(generateDict(l0, 2,
                "tank { type tank; role wall; " + corners + "layers " + std::to_string(layers) +
                "; sides (" + sides + "); }\n"));
            const TankCount expected = expectedTank(inner, walled, static_cast<std::size_t>(layers));
            CHECK(particles.fields.size() == expected.total);
            CHECK(count(particles, ParticleType::wall) == expected.wall);
            CHECK(count(particles, ParticleType::dummy) == expected.total - expected.wall);
            checkLayers(particles, min, max, 2, layers, l0);
        }
    }

    SECTION("top open (the default) and top closed")
    {
        const std::vector<std::array<bool, 2>> open = {{true, true}, {true, false}};
        const std::vector<std::array<bool, 2>> closed = {{true, true}, {true, true}};
        for (const std::string top : {"", "top open; ", "top closed; "}) {
            INFO("'" << top << "'");
            const auto particles = generate(generateDict(l0, 2,
                "tank { type tank; role wall; " + corners + "layers 2; " + top + "}\n"));
            const TankCount expected = expectedTank(inner, top == "top closed; " ? closed : open, 2);
            CHECK(particles.fields.size() == expected.total);
            CHECK(count(particles, ParticleType::wall) == expected.wall);
        }
    }
}

TEST_CASE("3D tanks", "[geometry][tank]")
{
    const double l0 = 0.1;
    const std::vector<std::size_t> inner = {4, 3, 5};
    const std::string corners = "min (0 0 0); max (0.4 0.3 0.5); ";
    SECTION("open top, 2 layers")
    {
        const auto particles = generate(generateDict(l0, 3, "tank { type tank; role wall; " + corners + "layers 2; }\n"));
        const TankCount expected = expectedTank(inner, {{true, true}, {true, false}, {true, true}}, 2);
        CHECK(particles.fields.size() == expected.total);
        CHECK(count(particles, ParticleType::wall) == expected.wall);
        checkLayers(particles, Vector::Zero(), Vector(0.4, 0.3, 0.5), 3, 2, l0);
    }
    SECTION("closed, 3 layers")
    {
        const auto particles = generate(generateDict(l0, 3,
            "tank { type tank; role wall; " + corners + "layers 3; top closed; }\n"));
        const TankCount expected = expectedTank(inner, {{true, true}, {true, true}, {true, true}}, 3);
        CHECK(particles.fields.size() == expected.total);
        CHECK(count(particles, ParticleType::wall) == expected.wall);
    }
    SECTION("sides (back bottom), 1 layer")
    {
        const auto particles = generate(generateDict(l0, 3,
            "tank { type tank; role wall; " + corners + "layers 1; sides (back bottom); }\n"));
        const TankCount expected = expectedTank(inner, {{false, false}, {true, false}, {true, false}}, 1);
        CHECK(particles.fields.size() == expected.total);
        CHECK(count(particles, ParticleType::dummy) == 0);
    }
}

TEST_CASE("a rectangular polygon holds what the same box holds", "[geometry][polygon]")
{
    const std::string origin = "origin (0 0);\n";
    const auto box = generate(generateDict(0.05, 2,
        "b { type box; role fluid; min (0.1 0.2); max (0.5 0.45); }\n", origin));
    const auto polygon = generate(generateDict(0.05, 2,
        "p { type polygon; role fluid; points ((0.1 0.2) (0.5 0.2) (0.5 0.45) (0.1 0.45)); }\n", origin));
    CHECK(polygon.fields.size() == cells(0.4, 0.05) * cells(0.25, 0.05));
    REQUIRE(polygon.fields.size() == box.fields.size());
    for (std::size_t i = 0; i < box.fields.size(); ++i) {
        CHECK(polygon.fields.position()[i] == box.fields.position()[i]);
    }
}

namespace {

// Lattice centres strictly inside a triangle, counted exactly in integers: coordinates in
// units of l0/2 from the origin, so the centres are the odd points.
std::size_t centresInsideTriangle(const std::array<std::array<std::int64_t, 2>, 3>& v)
{
    const auto cross = [](const std::array<std::int64_t, 2>& a, const std::array<std::int64_t, 2>& b,
                          std::int64_t x, std::int64_t y) {
        return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    };
    std::size_t inside = 0;
    for (std::int64_t y = -201; y <= 201; y += 2) {
        for (std::int64_t x = -201; x <= 201; x += 2) {
            const auto c0 = cross(v[0], v[1], x, y);
            const auto c1 = cross(v[1], v[2], x, y);
            const auto c2 = cross(v[2], v[0], x, y);
            inside += (c0 > 0 && c1 > 0 && c2 > 0) || (c0 < 0 && c1 < 0 && c2 < 0);
        }
    }
    return inside;
}

std::string pointList(const std::array<std::array<std::int64_t, 2>, 3>& v, double halfCell)
{
    std::string text = "(";
    for (const auto& point : v) {
        text += " (" + std::to_string(point[0] * halfCell) + " " + std::to_string(point[1] * halfCell) + ")";
    }
    return text + " )";
}

} // namespace

TEST_CASE("a triangle holds the lattice centres strictly inside it", "[geometry][polygon]")
{
    const double l0 = 0.01;
    // Vertices on half-cell points; some centres fall exactly on the edges (e.g. (15, 5)
    // on the first edge) and must be left out.
    const std::array<std::array<std::int64_t, 2>, 3> ccw = {{{2, 4}, {80, 10}, {30, 66}}};
    const std::array<std::array<std::int64_t, 2>, 3> cw = {{{30, 66}, {80, 10}, {2, 4}}};
    const std::array<std::array<std::int64_t, 2>, 3> slanted = {{{-40, -3}, {17, -60}, {-9, 51}}};
    for (const auto& triangle : {ccw, cw, slanted}) {
        const std::size_t expected = centresInsideTriangle(triangle);
        INFO(pointList(triangle, l0 / 2) << ": " << expected);
        REQUIRE(expected > 20);
        const auto particles = generate(generateDict(l0, 2,
            "t { type polygon; role wall; fill yes; points " + pointList(triangle, l0 / 2) + "; }\n", "origin (0 0);\n"));
        CHECK(particles.fields.size() == expected);
        CHECK(count(particles, ParticleType::wall) == expected);
    }
}

TEST_CASE("an unfilled polygon is a band of wall and dummy layers", "[geometry][polygon]")
{
    const auto particles = generate(generateDict(0.05, 2,
        "ring { type polygon; role wall; fill no; layers 2; points ((0.1 0.2) (0.5 0.2) (0.5 0.45) (0.1 0.45)); }\n",
        "origin (0 0);\n"));
    const std::size_t nx = 8;
    const std::size_t ny = 5;
    CHECK(particles.fields.size() == nx * ny - (nx - 4) * (ny - 4));
    CHECK(count(particles, ParticleType::wall) == nx * ny - (nx - 2) * (ny - 2));
    CHECK(count(particles, ParticleType::dummy) == (nx - 2) * (ny - 2) - (nx - 4) * (ny - 4));
}
