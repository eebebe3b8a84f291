#pragma once
// Shared by the geometry tests: a generateDict from text, generated in memory, and counts
// and distances computed from the particles themselves.

#include "core/Dictionary.hpp"
#include "geometry/ParticleGenerator.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace mps::test {

using namespace mps::geometry;

// A generateDict as the file `fileName` would hold it (the case is the folder above its
// folder, for shapes that read files).
inline GeneratedParticles generate(const std::string& text, const std::string& fileName = "system/generateDict")
{
    return ParticleGenerator(Dictionary::parse(text, fileName)).generate();
}

inline std::string generateDict(double l0, int dimension, const std::string& shapes, const std::string& extra = "")
{
    return "l0 " + std::to_string(l0) + ";\ndimension " + std::to_string(dimension) + ";\n" + extra +
           "shapes\n{\n" + shapes + "}\n";
}

// Particles of `type` made by shape `shape` (any shape when negative).
inline std::size_t count(const GeneratedParticles& particles, ParticleType type, long shape = -1)
{
    const auto& types = particles.fields.type();
    const auto& shapes = particles.fields.get<label>("shape");
    std::size_t n = 0;
    for (std::size_t i = 0; i < types.size(); ++i) {
        n += types[i] == static_cast<label>(type) && (shape < 0 || shapes[i] == shape);
    }
    return n;
}

// The smallest distance over all pairs, by brute force.
inline double minimumPairDistance(const std::vector<Vector>& points)
{
    double smallest = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = i + 1; j < points.size(); ++j) {
            smallest = std::min(smallest, (points[i] - points[j]).norm());
        }
    }
    return smallest;
}

// Lattice cells a length spans, for boxes whose corners lie on cell faces.
inline std::size_t cells(double length, double l0)
{
    return static_cast<std::size_t>(std::lround(length / l0));
}

} // namespace mps::test
