#pragma once
// Description
//     What a stage of the time step sees, the models' stages too: the particles, the
//     neighbour list of the positions the stage documents (pairs within kernel.maxRadius();
//     the positions may have moved since by less than a step's displacement), the step's
//     start time, its length and index, and the density.

#include "core/ParticleFields.hpp"
#include "core/Types.hpp"
#include "numerics/neighbours/NeighbourList.hpp"
#include "numerics/operators/KernelConstants.hpp"
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <limits>

namespace mps::numerics {

struct StepContext {
    const KernelConstants& kernel;
    ParticleFields& particles;
    const NeighbourList& neighbours;
    scalar time = 0;  // at the start of the step
    scalar deltaT = 0;
    label step = 0;   // the index of the step being taken
    scalar rho = 0;
    // A parallel run (solver/ParallelRun.hpp): this process owns the first `owned`
    // particles, the others are halo copies of other processes' particles, and a sum over
    // the particles (a body's force) adds the own ones and reduces over `processes`. On one
    // process every particle is its own and `processes` is null.
    const parallel::Communicator* processes = nullptr;
    std::size_t owned = std::numeric_limits<std::size_t>::max();

    std::size_t ownedCount() const { return std::min(owned, particles.size()); }
};

} // namespace mps::numerics
