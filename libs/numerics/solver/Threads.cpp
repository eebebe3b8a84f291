#include "numerics/solver/Threads.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mps::numerics {

namespace {

bool chosen = false;  // -threads was given, or the cores were shared: later calls keep the count
bool warned = false;  // the oversubscription warning is said once, however often the count is asked

// The count in use, with a warning when it is more than the cores this process may run on:
// then threads wait at every barrier for a partner the kernel has descheduled.
int inUse()
{
#ifdef _OPENMP
    const int threads = omp_get_max_threads();
    const int cores = omp_get_num_procs();  // affinity-aware in libgomp
    if (threads > cores && !warned) {
        warned = true;
        logWarning(std::to_string(threads) + " threads, more than the " + std::to_string(cores) +
                   " core(s) this process may run on: threads that outnumber the cores wait for "
                   "each other at every parallel loop (2.7 times slower measured); ask for at most " +
                   std::to_string(cores));
    }
    return threads;
#else
    return 1;
#endif
}

} // namespace

void addThreadsOption(Application& app)
{
    app.options().add_options()("threads", boost::program_options::value<int>(),
                                "OpenMP threads (default: OMP_NUM_THREADS, else the cores available)");
}

int configureThreads(const Arguments& args, int processesOnMachine)
{
    if (!args.has("threads")) {
#ifdef _OPENMP
        if (processesOnMachine > 1 && std::getenv("OMP_NUM_THREADS") == nullptr) {
            omp_set_num_threads(std::max(1, omp_get_num_procs() / processesOnMachine));
            chosen = true;
        }
#endif
        return configureThreads();
    }
    const int threads = args.get<int>("threads");
    if (threads < 1) {
        throw Error("option -threads: expected a thread count of at least 1, not " + std::to_string(threads));
    }
#ifdef _OPENMP
    omp_set_num_threads(threads);
    chosen = true;
#endif
    return inUse();
}

int configureThreads()
{
#ifdef _OPENMP
    if (!chosen && std::getenv("OMP_NUM_THREADS") == nullptr) {
        omp_set_num_threads(omp_get_num_procs());  // affinity-aware in libgomp
    }
#endif
    return inUse();
}

} // namespace mps::numerics
