#pragma once
// Loops over particles run on OpenMP threads only above this many particles: on small
// cases, and on a machine whose cores are shared, the barrier at the end of every parallel
// loop costs more than the loop (measured: ten times slower for 700 particles on two busy
// cores). Above it two threads ran the damBreak tutorial (8904 particles, to 0.3 s) 1.25 to
// 1.63 times as fast as one (benchmarks/compareRevisions, the lower figure while the second
// core was busier) and the 2226-particle dam break 1.05 times; with the threshold at 20000
// the 8904-particle case gained nothing from a second thread (20 December 2026).

#include <cstddef>

namespace mps::numerics {

inline constexpr std::ptrdiff_t parallelThreshold = 2000;

} // namespace mps::numerics
