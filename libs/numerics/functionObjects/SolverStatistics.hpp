#pragma once
// Description
//     Per-step statistics of the particle state, one row each time its writeControl asks
//     (every step by default) in
//     postProcessing/<name>/<startTime>/solverStatistics.dat, the figures that say whether
//     a run stays stable (tutorials/stability, docs/stability.md):
//       time  step  deltaT  particles  freeSurface  maxSpeed  maxPressure
//       minPairDistance  densityDeviation  removed  kineticEnergy  potentialEnergy
//       totalEnergy  energyChange  speedRatio  densityDeviationMax  deepSurface
//       pressureIterations  pressureConverged  outflow
//     minPairDistance: the smallest distance between two fluid particles, or a fluid and a
//     wall particle (final positions), in units of l0; inf when no two are neighbours (all
//     fluid particles scattered or lost). densityDeviation (mean) and
//     densityDeviationMax: |n*_i - n0| / n0 over fluid particles not on the free surface,
//     the drift that density error compensation is meant to remove. removed: fluid
//     particles that left the domain since the run started (uniform/time's count), outflow
//     those of them that left through its open faces (system/mpsSchemes domain): removed
//     minus outflow were lost.
//     Energies are of the fluid particles, each of mass rho l0^dimension (per metre of depth
//     in 2D): kinetic sum m|u|^2/2, potential sum m|g|(h - referenceHeight) with h the
//     height against constant/g (zero without that file). energyChange is
//     (totalEnergy - E0)/E0, E0 the total energy of the start time folder, so it is the
//     energy gained (> 0) or lost (< 0) as a fraction of the initial energy. speedRatio is
//     maxSpeed / sqrt(2 |g| height). deepSurface counts free-surface particles lower than
//     `surfaceDepth` l0 below the start's top of the fluid: none should appear inside still
//     water. pressureIterations and pressureConverged (1 or 0) are the step's pressure solve.
//     The header's comment lines give E0, referenceHeight and height. Every row is flushed,
//     so a run that stops (or is followed with tail -f) leaves whole rows only.
//
// Usage (system/controlDict)
//     functions
//     {
//         statistics
//         {
//             type            solverStatistics;
//             writeControl    timeStep;
//             writeInterval   1;       // steps between rows
//             // referenceHeight 0;    // m; default: the start's lowest fluid particle - l0/2
//             // height          0.3;  // H in m; default: the start's fluid height above
//             //                       // referenceHeight (top particle + l0/2)
//             // surfaceDepth    3;    // in l0
//         }
//     }

#include "numerics/functionObjects/FunctionObject.hpp"

#include <fstream>

namespace mps::numerics {

class SolverStatistics final : public FunctionObject {
public:
    explicit SolverStatistics(const FunctionObjectSetup& setup);

    void sample(const ParticleState& state) override;
    bool needsNeighbours() const override { return true; }  // the closest pair

private:
    Vector g_ = Vector::Zero();
    scalar particleMass_ = 0;
    scalar referenceHeight_ = 0;
    scalar height_ = 0;
    scalar surfaceLevel_ = 0;  // below this a free-surface particle counts as deep
    scalar initialEnergy_ = 0;
    std::ofstream out_;

    scalar heightOf(const Vector& x) const;
    scalar potentialEnergy(const Vector& x) const;
};

} // namespace mps::numerics
