#pragma once
// Small lattices and a brute-force neighbour list for the numerics tests (independent of
// the neighbour-search library, so that these tests check the operators alone).

#include "core/ParticleFields.hpp"
#include "mps/NeighbourList.hpp"

#include <cstdint>
#include <vector>

namespace mps::test {

inline NeighbourList bruteForceNeighbours(const std::vector<Vector>& x, scalar radius)
{
    NeighbourList list;
    list.offsets.push_back(0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (std::size_t j = 0; j < x.size(); ++j) {
            const scalar r = (x[j] - x[i]).norm();
            if (j != i && r < radius) {
                list.indices.push_back(static_cast<std::uint32_t>(j));
                list.distances.push_back(r);
            }
        }
        list.offsets.push_back(list.indices.size());
    }
    return list;
}

// columns x rows points at spacing l0, point (a, b) at index b * columns + a.
inline std::vector<Vector> squareLattice(int columns, int rows, scalar l0)
{
    std::vector<Vector> x;
    for (int b = 0; b < rows; ++b) {
        for (int a = 0; a < columns; ++a) {
            x.emplace_back(a * l0, b * l0, 0.0);
        }
    }
    return x;
}

inline std::vector<std::uint8_t> allOf(std::size_t n) { return std::vector<std::uint8_t>(n, 1); }

} // namespace mps::test
