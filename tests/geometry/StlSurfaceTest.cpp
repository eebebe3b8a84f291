// STL surfaces (type stl): particle counts of cubes (exact when aligned with the cell faces)
// and of an icosphere (against the centres below every facet's plane, and its volume within
// the lattice's boundary error), the band of an unfilled surface, a hollow solid, and every
// bad surface and file as an error naming the file and the generateDict entry.

#include "GenerateHelpers.hpp"
#include "StlFiles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace mps;
using namespace mps::test;

namespace {

const double pi = 3.14159265358979323846;
const double l0 = 0.0625;  // 1/16: cube corners and cell faces exact in single precision

// A 3D generateDict of one STL shape `obstacle` whose entries are `entries`; with the
// origin given, the shape's sub-dictionary starts on line 6, its `file` is on line 9 and
// `entries` start on line 10.
std::string stlDict(const std::string& entries, double spacing = l0, const std::string& extra = "origin (0 0 0);\n")
{
    return generateDict(spacing, 3, "obstacle\n{\n    type stl;\n    file \"constant/geometry/obstacle.stl\";\n" +
                                        entries + "}\n",
                        extra);
}

// Sites of a convex solid by their depth below it: the least distance to its facets'
// planes (negative outside), which for a convex solid is the distance to its surface.
struct DepthCounts {
    std::size_t inside = 0;  // deeper than the tolerance
    std::size_t wall = 0;    // of a band: less than l0 deep
    std::size_t dummy = 0;   // of a band `layers` thick: the rest
};

DepthCounts countByDepth(const std::vector<Facet>& facets, const Lattice& lattice, int layers)
{
    std::vector<Vector> normals;
    std::vector<double> offsets;
    Vector low = facets.front()[0];
    Vector high = low;
    for (const auto& facet : facets) {
        const Vector normal = (facet[1] - facet[0]).cross(facet[2] - facet[0]).normalized();
        normals.push_back(normal);
        offsets.push_back(normal.dot(facet[0]));
        for (const auto& corner : facet) {
            low = low.cwiseMin(corner);
            high = high.cwiseMax(corner);
        }
    }
    const double spacing = lattice.l0();
    const double tolerance = lattice.tolerance();
    DepthCounts counts;
    const auto first = ((low - lattice.origin()) / spacing).array().floor() - 1;
    const auto last = ((high - lattice.origin()) / spacing).array().ceil() + 1;
    for (auto k = int(first.z()); k <= int(last.z()); ++k) {
        for (auto j = int(first.y()); j <= int(last.y()); ++j) {
            for (auto i = int(first.x()); i <= int(last.x()); ++i) {
                const Vector centre = lattice.centre({i, j, k});
                double depth = std::numeric_limits<double>::max();
                for (std::size_t f = 0; f < normals.size(); ++f) {
                    depth = std::min(depth, offsets[f] - normals[f].dot(centre));
                }
                counts.inside += depth > tolerance;
                counts.wall += depth > tolerance && depth < spacing - tolerance;
                counts.dummy += depth >= spacing - tolerance && depth < layers * spacing - tolerance;
            }
        }
    }
    return counts;
}

std::string errorOf(const std::string& text, const std::string& fileName)
{
    try {
        generate(text, fileName);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("a cube STL aligned with the cell faces holds one particle per cell", "[geometry][stl]")
{
    const ScratchCase scratch("alignedCube");
    const auto facets = cubeFacets(Vector::Constant(0.125), Vector::Constant(0.625));
    const std::size_t cells = 8 * 8 * 8;
    SECTION("ascii")
    {
        writeAsciiStl(scratch.geometry("obstacle.stl"), facets);
        const auto particles = generate(stlDict("role fluid;\n"), scratch.generateDict());
        CHECK(count(particles, ParticleType::fluid) == cells);
        CHECK(particles.fields.size() == cells);
    }
    SECTION("binary, as wall")
    {
        writeBinaryStl(scratch.geometry("obstacle.stl"), facets);
        const auto particles = generate(stlDict("role wall;\n"), scratch.generateDict());
        CHECK(count(particles, ParticleType::wall) == cells);
        CHECK(particles.fields.size() == cells);
    }
    SECTION("binary with a header that starts with 'solid', as some exporters write")
    {
        writeBinaryStl(scratch.geometry("obstacle.stl"), facets, "solid cube");
        CHECK(generate(stlDict("role fluid;\n"), scratch.generateDict()).fields.size() == cells);
    }
    SECTION("in mm, scaled and translated; its lower corner the default lattice origin")
    {
        writeBinaryStl(scratch.geometry("obstacle.stl"), cubeFacets(Vector::Zero(), Vector::Constant(500)));
        const auto particles = generate(stlDict("role fluid;\nscale 0.001;\ntranslate (1 2 3);\n", l0, ""),
                                        scratch.generateDict());
        CHECK(particles.fields.size() == cells);
        CHECK((particles.lattice.origin() - Vector(1, 2, 3)).norm() < 1e-12);
        CHECK((particles.boundsMax - Vector::Constant(0.5 - l0 / 2) - Vector(1, 2, 3)).norm() < 1e-9);
    }
}

TEST_CASE("sites on an STL surface are outside it", "[geometry][stl]")
{
    // The faces pass through the centres (i + 1/2) l0: of 9 centres along each edge, the
    // 7 between the faces are inside.
    const ScratchCase scratch("cubeThroughCentres");
    writeBinaryStl(scratch.geometry("obstacle.stl"), cubeFacets(Vector::Constant(1.5 * l0), Vector::Constant(9.5 * l0)));
    const auto particles = generate(stlDict("role fluid;\n"), scratch.generateDict());
    CHECK(particles.fields.size() == 7 * 7 * 7);
}

TEST_CASE("an icosphere STL holds the centres below all its facets", "[geometry][stl]")
{
    const ScratchCase scratch("icosphere");
    const double spacing = 0.0125;
    const double radius = 0.2;  // 16 l0
    const Vector centre(0.5031, 0.4987, 0.5123);
    const auto facets = icosphereFacets(centre, radius, 4);
    REQUIRE(facets.size() == 5120);
    const Lattice lattice(3, spacing, Vector::Zero());

    writeAsciiStl(scratch.geometry("obstacle.stl"), facets);
    const auto ascii = generate(stlDict("role fluid;\n", spacing), scratch.generateDict());
    const DepthCounts expected = countByDepth(facets, lattice, 2);
    CHECK(ascii.fields.size() == expected.inside);

    writeBinaryStl(scratch.geometry("obstacle.stl"), facets);
    const auto binary = generate(stlDict("role fluid;\n", spacing), scratch.generateDict());
    CHECK(binary.fields.position() == ascii.fields.position());

    SECTION("its count against its volume")
    {
        // The polyhedron's volume and area, from its facets (a cone to the centre each).
        double volume = 0;
        double area = 0;
        for (const auto& facet : facets) {
            const Vector normal = (facet[1] - facet[0]).cross(facet[2] - facet[0]);
            volume += (facet[0] - centre).dot(normal) / 6;
            area += normal.norm() / 2;
        }
        // The lattice's boundary error, from the area A: the cells (l0 cubes about their
        // centres) of the centres inside lie within the polyhedron grown by s = sqrt(3)/2 l0,
        // half a cell's diagonal, of volume V + A s + M s^2 + 4/3 pi s^3 (Steiner), where
        // the mean curvature integral M is at most the circumscribed sphere's, 4 pi R. And
        // the polyhedron shrunk by s, of volume at least V - A s (its inner parallel bodies
        // have areas below A), lies in cells of centres inside.
        const double s = std::sqrt(3.0) / 2 * spacing;
        const double counted = ascii.fields.size() * spacing * spacing * spacing;
        INFO("particles " << ascii.fields.size() << ", volume / l0^3 " << volume / std::pow(spacing, 3)
                          << ", area / l0^2 " << area / (spacing * spacing));
        CHECK(counted >= volume - area * s);
        CHECK(counted <= volume + area * s + 4 * pi * radius * s * s + 4 * pi * s * s * s / 3);
    }
    SECTION("unfilled: a band 2 layers thick")
    {
        const auto band = generate(stlDict("role wall;\nfill no;\nlayers 2;\n", spacing), scratch.generateDict());
        CHECK(count(band, ParticleType::wall) == expected.wall);
        CHECK(count(band, ParticleType::dummy) == expected.dummy);
        CHECK(band.fields.size() == expected.wall + expected.dummy);
    }
}

TEST_CASE("an unfilled cube STL is a band of wall and dummy layers", "[geometry][stl]")
{
    const ScratchCase scratch("cubeBand");
    writeAsciiStl(scratch.geometry("obstacle.stl"), cubeFacets(Vector::Constant(0.125), Vector::Constant(0.625)));
    // 8 cells along each edge: the outer shell of cells is wall, the next ones dummy.
    for (const int layers : {1, 2, 3}) {
        INFO("layers " << layers);
        const auto particles = generate(stlDict("role wall;\nfill no;\nlayers " + std::to_string(layers) + ";\n"),
                                        scratch.generateDict());
        const std::size_t inner = 8 - 2 * layers;
        CHECK(count(particles, ParticleType::wall) == 8 * 8 * 8 - 6 * 6 * 6);
        CHECK(count(particles, ParticleType::dummy) == 6 * 6 * 6 - inner * inner * inner);
        CHECK(particles.fields.size() == 8 * 8 * 8 - inner * inner * inner);
    }
}

TEST_CASE("a shell inside a shell is a hollow solid", "[geometry][stl]")
{
    const ScratchCase scratch("hollowCube");
    auto facets = cubeFacets(Vector::Constant(0.125), Vector::Constant(0.625));
    const auto inner = cubeFacets(Vector::Constant(0.25), Vector::Constant(0.5));
    facets.insert(facets.end(), inner.begin(), inner.end());
    writeBinaryStl(scratch.geometry("obstacle.stl"), facets);
    const auto particles = generate(stlDict("role wall;\n"), scratch.generateDict());
    CHECK(particles.fields.size() == 8 * 8 * 8 - 4 * 4 * 4);
}

TEST_CASE("bad STL surfaces and files: an error at the generateDict entry naming the file", "[geometry][stl][errors]")
{
    const ScratchCase scratch("bad");
    const fs::path file = scratch.geometry("obstacle.stl");
    const std::string named = "STL file '" + file.string() + "'";
    const std::string atFile =
        scratch.generateDict() + ":9: keyword 'file' in dictionary 'generateDict.shapes.obstacle': " + named;
    const auto cube = cubeFacets(Vector::Constant(0.125), Vector::Constant(0.625));

    SECTION("missing")
    {
        CHECK(errorOf(stlDict("role wall;\n"), scratch.generateDict()) == atFile + " does not exist or is not a file");
    }
    SECTION("open: a face left out")
    {
        writeBinaryStl(file, {cube.begin(), cube.end() - 2});
        CHECK_THAT(errorOf(stlDict("role wall;\n"), scratch.generateDict()),
                   Catch::Matchers::StartsWith(atFile + " is not closed: 4 edges belong to one triangle only (the "
                                                        "surface has a hole), e.g. the edge from"));
    }
    SECTION("a facet turned over")
    {
        auto flipped = cube;
        std::swap(flipped[5][1], flipped[5][2]);
        writeAsciiStl(file, flipped);
        CHECK_THAT(errorOf(stlDict("role wall;\n"), scratch.generateDict()),
                   Catch::Matchers::StartsWith(atFile + " is inconsistently oriented (the corners of every triangle "
                                                        "must turn the same way seen from outside): 3 edges are run "
                                                        "in the same direction by both their triangles, e.g."));
    }
    SECTION("a facet twice")
    {
        auto doubled = cube;
        doubled.push_back(cube[3]);
        writeAsciiStl(file, doubled);
        CHECK_THAT(errorOf(stlDict("role wall;\n"), scratch.generateDict()),
                   Catch::Matchers::StartsWith(atFile + " is not a manifold: 3 edges are shared by more than two "
                                                        "triangles, e.g.") &&
                       Catch::Matchers::EndsWith("(3 triangles)"));
    }
    SECTION("a truncated binary file")
    {
        writeBinaryStl(file, cube);
        fs::resize_file(file, fs::file_size(file) - 30);
        CHECK(errorOf(stlDict("role wall;\n"), scratch.generateDict()) ==
              atFile + " is neither a binary STL file (its header gives 12 facets, which take 684 bytes, but the "
                       "file has 654: is it truncated?) nor an ascii one (which starts with 'solid')");
    }
    SECTION("a truncated ascii file")
    {
        writeAsciiStl(file, cube);
        fs::resize_file(file, fs::file_size(file) / 2);
        CHECK_THAT(errorOf(stlDict("role wall;\n"), scratch.generateDict()),
                   Catch::Matchers::StartsWith(atFile + " cannot be read: "));
    }
    SECTION("a vertex that is not a number")
    {
        fs::create_directories(file.parent_path());
        std::ofstream(file) << "solid bad\n facet normal 0 0 0\n  outer loop\n   vertex 0 0 zero\n";
        CHECK_THAT(errorOf(stlDict("role wall;\n"), scratch.generateDict()),
                   Catch::Matchers::StartsWith(atFile + " cannot be read: "));
    }
    SECTION("no facets")
    {
        writeAsciiStl(file, {});
        CHECK(errorOf(stlDict("role wall;\n"), scratch.generateDict()) == atFile + " holds no triangles");
    }
    SECTION("a 2D case")
    {
        writeAsciiStl(file, cube);
        CHECK(errorOf(generateDict(l0, 2, "obstacle { type stl; role wall; file \"constant/geometry/obstacle.stl\"; }\n"),
                      scratch.generateDict()) ==
              scratch.generateDict() + ":5: keyword 'type' in dictionary 'generateDict.shapes.obstacle': STL "
                                       "surfaces are 3D only, but the case has dimension 2");
    }
    SECTION("entries")
    {
        writeAsciiStl(file, cube);
        CHECK_THAT(errorOf(stlDict("role wall;\nscale 0;\n"), scratch.generateDict()),
                   Catch::Matchers::EndsWith(":11: keyword 'scale' in dictionary 'generateDict.shapes.obstacle': "
                                             "expected a positive factor, found 0"));
        CHECK_THAT(errorOf(stlDict("role fluid;\nfill no;\nlayers 2;\n"), scratch.generateDict()),
                   Catch::Matchers::Contains(":11: keyword 'fill' in dictionary 'generateDict.shapes.obstacle': a "
                                             "fluid STL surface must be filled (fill yes)"));
        CHECK_THAT(errorOf(stlDict("role wall;\nscale 2;\ntranslate (1 2);\n"), scratch.generateDict()),
                   Catch::Matchers::Contains(":12: keyword 'translate' in dictionary 'generateDict.shapes.obstacle': "
                                             "expected a point (x y z)"));
    }
}
