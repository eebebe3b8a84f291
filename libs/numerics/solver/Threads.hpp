#pragma once
// Description
//     How many OpenMP threads a tool uses: `-threads N` when given, else OMP_NUM_THREADS
//     when set, else the cores this process may run on (its CPU affinity: all of the
//     machine's, or what taskset, a container or a batch scheduler gives it), as
//     DualSPHysics and OpenMP programs do. On a machine whose cores are busy with other
//     work, ask for fewer: a thread that waits for a descheduled partner at every barrier
//     once made the l0 = 0.005 m dam break 2.7 times slower (docs/validation.md). More
//     threads than the cores available run, with a warning in the log. The processes of a
//     parallel run on one machine share its cores.
//
// Usage
//     mpsSolve -case damBreak -threads 2          // or: OMP_NUM_THREADS=2 mpsSolve ...
//     app.options() gets it from addThreadsOption(app); in run(): configureThreads(args)

#include "core/Application.hpp"

namespace mps::numerics {

// Adds `-threads N` to a tool's options.
void addThreadsOption(Application& app);

// Sets the thread count from -threads (an Error unless it is at least 1), else as
// configureThreads() with the cores shared by `processesOnMachine` processes of a parallel
// run (two processes on two cores: one thread each); returns the count in use.
int configureThreads(const Arguments& args, int processesOnMachine = 1);

// Keeps a count set before by -threads; else OMP_NUM_THREADS when set, else the cores
// available. Returns the count in use.
int configureThreads();

} // namespace mps::numerics
