#pragma once
// Loops over particles run on OpenMP threads only above this many particles: on small
// cases, and on a machine whose cores are shared, the barrier at the end of every parallel
// loop costs more than the loop (measured: ten times slower for 700 particles on two busy
// cores). Above it two threads ran the damBreak tutorial (8904 particles, to 0.3 s) 1.25 to
// 1.63 times as fast as one (benchmarks/compareRevisions, the lower figure while the second
// core was busier) and the 2226-particle dam break 1.05 times; with the threshold at 20000
// the 8904-particle case gained nothing from a second thread (20 December 2026).
//
// balancedRange: for a loop whose work is on the particles a mask admits (the fluid
// particles of a neighbour loop), the calling thread's contiguous range of [0, count)
// holding its equal share of them. The wall particles come first in a generated case, so
// the plain split gave one thread 60 % more fluid than the other.
//     #pragma omp parallel if (count > parallelThreshold)
//     {
//         const auto [begin, end] = balancedRange(count, fluid);
//         for (std::ptrdiff_t i = begin; i < end; ++i) { ... }
//     }

#include "numerics/Mask.hpp"

#include <omp.h>

#include <cstddef>
#include <utility>

namespace mps::numerics {

inline constexpr std::ptrdiff_t parallelThreshold = 2000;

inline std::pair<std::ptrdiff_t, std::ptrdiff_t> balancedRange(std::ptrdiff_t count, Mask weight)
{
    const int threads = omp_get_num_threads();
    if (threads == 1) {
        return {0, count};
    }
    const int thread = omp_get_thread_num();
    std::ptrdiff_t total = 0;
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        total += weight[i] != 0;
    }
    // The range holds the admitted particles of ranks [total t / T, total (t + 1) / T).
    const std::ptrdiff_t first = total * thread / threads;
    const std::ptrdiff_t last = total * (thread + 1) / threads;
    std::ptrdiff_t begin = thread == 0 ? 0 : -1;
    std::ptrdiff_t end = thread == threads - 1 ? count : -1;
    std::ptrdiff_t rank = 0;
    for (std::ptrdiff_t i = 0; i < count && (begin < 0 || end < 0); ++i) {
        if (weight[i] != 0) {
            if (rank == first && begin < 0) {
                begin = i;
            }
            if (rank == last && end < 0) {
                end = i;
            }
            ++rank;
        }
    }
    begin = begin < 0 ? count : begin;  // no admitted particle of its own: an empty range
    end = end < 0 ? count : end;
    return {begin, end < begin ? begin : end};
}

} // namespace mps::numerics
