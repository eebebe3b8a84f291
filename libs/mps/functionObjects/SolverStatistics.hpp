#pragma once
// Description
//     Per-step statistics of the particle state, one row every `interval` steps in
//     postProcessing/<name>/<startTime>/solverStatistics.dat:
//       time  step  deltaT  particles  freeSurface  maxSpeed  maxPressure
//       minPairDistance  densityDeviation
//     minPairDistance: the smallest distance between two fluid particles, or a fluid and a
//     wall particle (final positions), in units of l0. densityDeviation: the mean of
//     |n*_i - n0| / n0 over fluid particles not on the free surface, the drift that density
//     error compensation is meant to remove.
//
// Usage (system/controlDict)
//     functions { statistics { type solverStatistics; interval 1; } }

#include "mps/FunctionObject.hpp"

#include <fstream>

namespace mps {

class SolverStatistics final : public FunctionObject {
public:
    explicit SolverStatistics(const FunctionObjectSetup& setup);

    void execute(const SolverState& state) override;
    void end() override { out_.flush(); }

private:
    label interval_;
    std::ofstream out_;
};

} // namespace mps
