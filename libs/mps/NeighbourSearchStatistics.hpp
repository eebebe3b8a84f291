#pragma once
// Description
//     What a neighbour search did since it was created: how often each phase ran and the
//     wall-clock time spent in it. The benchmark compares strategies phase by phase (as
//     Sun et al. do in their figure 3) and the tests check the Verlet rebuild rule with it.
//       cell build     sorting the particles into cells (and copying positions in cell order)
//       Verlet build   generating the candidate list within radius + skin
//       list build     the neighbour list itself: refined from the Verlet list, or searched
//                      directly in the cells

#include "core/Types.hpp"

#include <chrono>
#include <cstddef>

namespace mps {

struct NeighbourSearchStatistics {
    std::size_t updates = 0;
    std::size_t cellBuilds = 0;
    std::size_t verletBuilds = 0;  // the first build counts; rebuilds are verletBuilds - 1
    std::size_t listBuilds = 0;

    double cellBuildSeconds = 0;
    double verletBuildSeconds = 0;
    double listBuildSeconds = 0;

    double totalSeconds() const { return cellBuildSeconds + verletBuildSeconds + listBuildSeconds; }
};

// Adds the time from construction to destruction to a counter.
class NeighbourSearchTimer {
public:
    explicit NeighbourSearchTimer(double& seconds)
        : seconds_(seconds), start_(std::chrono::steady_clock::now())
    {
    }
    ~NeighbourSearchTimer()
    {
        seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    NeighbourSearchTimer(const NeighbourSearchTimer&) = delete;
    NeighbourSearchTimer& operator=(const NeighbourSearchTimer&) = delete;

private:
    double& seconds_;
    std::chrono::steady_clock::time_point start_;
};

} // namespace mps
