#pragma once
// Small lattices and a brute-force neighbour list for the numerics tests (independent of
// the neighbour-search library, so that these tests check the operators alone).

#include "core/ParticleFields.hpp"
#include "numerics/neighbours/NeighbourList.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mps::test {

using namespace mps::numerics;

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

// side^3 points of a cubic lattice of spacing l0, x fastest, then y, then z.
inline std::vector<Vector> cubicLattice(int side, scalar l0)
{
    std::vector<Vector> x;
    for (int c = 0; c < side; ++c) {
        for (int b = 0; b < side; ++b) {
            for (int a = 0; a < side; ++a) {
                x.emplace_back(a * l0, b * l0, c * l0);
            }
        }
    }
    return x;
}

inline std::vector<std::uint8_t> allOf(std::size_t n) { return std::vector<std::uint8_t>(n, 1); }

// The corner of a tank at spacing l0: a floor and a left wall of one wall layer (type 1)
// and two dummy layers (type 2) around fluid (type 0) of `columns` x `rows` points; the
// floor runs on `floorBeyond` columns past the fluid. Point (a, b) lies at
// ((a + 1/2) l0, (b + 1/2) l0), a and b from -3, row by row.
inline void tankCorner(int columns, int rows, int floorBeyond, scalar l0, std::vector<Vector>& x,
                       std::vector<label>& types)
{
    for (int b = -3; b < rows; ++b) {
        for (int a = -3; a < (b < 0 ? columns + floorBeyond : columns); ++a) {
            const int layer = std::max(-1 - a, -1 - b);  // negative inside the fluid
            x.emplace_back((a + 0.5) * l0, (b + 0.5) * l0, 0.0);
            types.push_back(layer < 0 ? 0 : layer == 0 ? 1 : 2);
        }
    }
}

} // namespace mps::test
