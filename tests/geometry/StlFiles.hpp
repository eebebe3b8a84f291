#pragma once
// Shared by the STL tests: closed surfaces as lists of facets (a cube, an icosphere),
// written as ascii or binary STL files into case folders of their own.

#include "core/Types.hpp"

#include <Eigen/Geometry>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace mps::test {

namespace fs = std::filesystem;

// Three corners, counter-clockwise seen from outside.
using Facet = std::array<Vector, 3>;

// A point rounded to multiples of 2^-20, which single precision (the STL files') holds
// exactly for coordinates below 8. (Rounding through a float instead does not survive
// g++ 12's vectorizer at -O2 and above: it drops the round trip.)
inline Vector onStlGrid(const Vector& point)
{
    return point.unaryExpr([](double x) { return std::ldexp(std::round(std::ldexp(x, 20)), -20); });
}

// Turns a facet of a surface that is star-shaped about `centre` to face away from it.
inline Facet outward(Facet facet, const Vector& centre)
{
    const Vector normal = (facet[1] - facet[0]).cross(facet[2] - facet[0]);
    if (normal.dot(facet[0] + facet[1] + facet[2] - 3 * centre) < 0) {
        std::swap(facet[1], facet[2]);
    }
    return facet;
}

// Each face cut along the diagonal from its lowest corner.
inline std::vector<Facet> cubeFacets(const Vector& min, const Vector& max)
{
    std::vector<Facet> facets;
    const Vector centre = (min + max) / 2;
    for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3;
        const int v = (axis + 2) % 3;
        for (const double side : {min[axis], max[axis]}) {
            std::array<Vector, 4> quad;
            for (int corner = 0; corner < 4; ++corner) {
                quad[corner][axis] = side;
                quad[corner][u] = corner == 1 || corner == 2 ? max[u] : min[u];
                quad[corner][v] = corner >= 2 ? max[v] : min[v];
            }
            facets.push_back(outward({onStlGrid(quad[0]), onStlGrid(quad[1]), onStlGrid(quad[2])}, centre));
            facets.push_back(outward({onStlGrid(quad[0]), onStlGrid(quad[2]), onStlGrid(quad[3])}, centre));
        }
    }
    return facets;
}

// An icosahedron whose faces are cut into four `subdivisions` times, every corner pushed
// out onto the sphere: 20 4^subdivisions facets, corners in single precision.
inline std::vector<Facet> icosphereFacets(const Vector& centre, double radius, int subdivisions)
{
    const double phi = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vector> corners;
    for (const double a : {-1.0, 1.0}) {
        for (const double b : {-phi, phi}) {
            corners.emplace_back(a, b, 0);
            corners.emplace_back(0, a, b);
            corners.emplace_back(b, 0, a);
        }
    }
    // The 20 faces: the triples of corners an edge (length 2) apart from each other.
    std::vector<std::array<Vector, 3>> faces;
    const auto edge = [](const Vector& p, const Vector& q) { return std::abs((p - q).norm() - 2) < 1e-9; };
    for (std::size_t i = 0; i < corners.size(); ++i) {
        for (std::size_t j = i + 1; j < corners.size(); ++j) {
            for (std::size_t k = j + 1; k < corners.size(); ++k) {
                if (edge(corners[i], corners[j]) && edge(corners[j], corners[k]) && edge(corners[k], corners[i])) {
                    faces.push_back({corners[i].normalized(), corners[j].normalized(), corners[k].normalized()});
                }
            }
        }
    }
    for (int level = 0; level < subdivisions; ++level) {
        std::vector<std::array<Vector, 3>> finer;
        for (const auto& [a, b, c] : faces) {
            // a + b is b + a: the two faces at an edge make the same midpoint.
            const Vector ab = (a + b).normalized();
            const Vector bc = (b + c).normalized();
            const Vector ca = (c + a).normalized();
            finer.insert(finer.end(), {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}});
        }
        faces = std::move(finer);
    }
    std::vector<Facet> facets;
    for (const auto& face : faces) {
        const auto place = [&](const Vector& unit) { return onStlGrid(centre + radius * unit); };
        facets.push_back(outward({place(face[0]), place(face[1]), place(face[2])}, centre));
    }
    return facets;
}

inline void writeAsciiStl(const fs::path& file, const std::vector<Facet>& facets)
{
    fs::create_directories(file.parent_path());
    std::FILE* out = std::fopen(file.c_str(), "w");
    std::fprintf(out, "solid test\n");
    for (const auto& facet : facets) {
        std::fprintf(out, "  facet normal 0 0 0\n    outer loop\n");
        for (const auto& corner : facet) {
            // 9 significant digits read back as the same float.
            std::fprintf(out, "      vertex %.9g %.9g %.9g\n", corner.x(), corner.y(), corner.z());
        }
        std::fprintf(out, "    endloop\n  endfacet\n");
    }
    std::fprintf(out, "endsolid test\n");
    std::fclose(out);
}

// `header` fills the 80-byte header, padded with spaces (binary files may start with
// "solid" too).
inline void writeBinaryStl(const fs::path& file, const std::vector<Facet>& facets,
                           const std::string& header = "binary STL of the mps tests")
{
    static_assert(std::endian::native == std::endian::little, "binary STL is little endian");
    fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    std::string text = header;
    text.resize(80, ' ');
    out.write(text.data(), 80);
    const auto count = static_cast<std::uint32_t>(facets.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& facet : facets) {
        std::array<float, 12> values{};  // the normal (left zero: readers recompute it), the corners
        for (int corner = 0; corner < 3; ++corner) {
            for (int axis = 0; axis < 3; ++axis) {
                values[3 + 3 * corner + axis] = static_cast<float>(facet[corner][axis]);
            }
        }
        out.write(reinterpret_cast<const char*>(values.data()), sizeof(values));
        out.write("\0\0", 2);  // attribute byte count
    }
}

// A case folder of its own below the system's temporary folder, removed when the test ends.
class ScratchCase {
public:
    explicit ScratchCase(const std::string& name)
        : root_(fs::temp_directory_path() / ("mpsStlTest-" + std::to_string(getpid())) / name)
    {
        fs::remove_all(root_);
        fs::create_directories(root_ / "system");
    }
    ~ScratchCase()
    {
        std::error_code error;
        fs::remove_all(root_, error);
        fs::remove(root_.parent_path(), error);  // when no other case is left in it
    }
    ScratchCase(const ScratchCase&) = delete;
    ScratchCase& operator=(const ScratchCase&) = delete;

    const fs::path& root() const { return root_; }
    // Where generateDict is read from: the generator takes the case to be its parent's parent.
    std::string generateDict() const { return (root_ / "system/generateDict").string(); }
    fs::path geometry(const std::string& file) const { return root_ / "constant/geometry" / file; }

private:
    fs::path root_;
};

} // namespace mps::test
