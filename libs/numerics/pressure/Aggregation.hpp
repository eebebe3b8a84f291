#pragma once
// Description
//     Aggregates of neighbouring unknowns for the two-level preconditioners
//     (TwoLevelPreconditioner.hpp on one process, DistributedTwoLevel.hpp over several):
//     grown from the matrix graph alone, greedily and breadth first, to `depth` neighbour
//     hops from a seed. Each thread aggregates the unknowns of its own contiguous range and
//     grows no aggregate across the range's ends, so that the aggregation is not a serial
//     part of every step; with one thread it is the plain greedy aggregation.

#include "numerics/pressure/PressureSolver.hpp"

#include <vector>

namespace mps::numerics {

struct Aggregates {
    std::vector<int> of;      // per unknown: its aggregate
    std::vector<int> members; // the unknowns, aggregate by aggregate
    std::vector<int> start;   // aggregate a: members[start[a], start[a + 1])

    int count() const { return static_cast<int>(start.size()) - 1; }
};

// Aggregates the first `rows` unknowns of A (rows and columns [0, rows); the entries of
// other columns are not followed).
void aggregate(const SparseMatrix& A, int rows, int depth, Aggregates& aggregates);

} // namespace mps::numerics
