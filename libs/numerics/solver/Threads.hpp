#pragma once
// Description
//     How many OpenMP threads a tool uses: `-threads N` when given, else OMP_NUM_THREADS
//     when set, else one. Like an OpenFOAM solver, which runs serial unless started in
//     parallel, the default is one thread: on a machine whose cores are shared with other
//     work, threads that wait for a descheduled partner at every barrier made the
//     l0 = 0.005 m dam break 2.7 times slower (970 s against 359 s, the neighbour search 11
//     times; docs/validation.md). A second thread gains 1.25 to 1.63 times on the
//     damBreak tutorial (numerics/Parallel.hpp).
//
// Usage
//     mpsSolve -case damBreak -threads 2          // or: OMP_NUM_THREADS=2 mpsSolve ...
//     app.options() gets it from addThreadsOption(app); in run(): configureThreads(args)

#include "core/Application.hpp"

namespace mps::numerics {

// Adds `-threads N` to a tool's options.
void addThreadsOption(Application& app);

// Sets the thread count from -threads (an Error unless it is at least 1), else as
// configureThreads(); returns the count in use.
int configureThreads(const Arguments& args);

// Keeps a count set before by -threads; else OMP_NUM_THREADS when set, else one. Returns
// the count in use.
int configureThreads();

} // namespace mps::numerics
