#include "numerics/solver/Threads.hpp"

#include <cstdlib>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mps::numerics {

namespace {

bool requestedByOption = false;  // -threads was given: later calls keep its count

} // namespace

void addThreadsOption(Application& app)
{
    app.options().add_options()("threads", boost::program_options::value<int>(),
                                "OpenMP threads (default: OMP_NUM_THREADS, else the cores available)");
}

int configureThreads(const Arguments& args)
{
    if (!args.has("threads")) {
        return configureThreads();
    }
    const int threads = args.get<int>("threads");
    if (threads < 1) {
        throw Error("option -threads: expected a thread count of at least 1, not " + std::to_string(threads));
    }
#ifdef _OPENMP
    omp_set_num_threads(threads);
    requestedByOption = true;
    return omp_get_max_threads();
#else
    return 1;
#endif
}

int configureThreads()
{
#ifdef _OPENMP
    if (!requestedByOption && std::getenv("OMP_NUM_THREADS") == nullptr) {
        omp_set_num_threads(omp_get_num_procs());  // affinity-aware in libgomp
    }
    return omp_get_max_threads();
#else
    return 1;
#endif
}

} // namespace mps::numerics
