#pragma once
// Description
//     The bounds of the "what stable means", each a function so that a case's test
//     asserts those the solver meets and an open target it does not yet meet is a separate,
//     `[!mayfail]` test case with the same physical bound (docs/stability.md):
//     - a stable run: it ends normally with finite figures, no two particles come closer
//       than 0.3 l0 (the paper's collision distance: closer pairs are clusters), every
//       pressure solve converges, and the mean number density error of interior particles
//       stays below 5 % (beyond that the "incompressible" water has visibly lost volume);
//     - no particle lost: the cases' domains are open above their open tops (a splash
//       leaving there is outflow), so a particle lost went through a wall;
//     - no energy gain where nothing forces the flow: kinetic + potential energy may exceed
//       the initial one by at most 2 % of it (numerical error of projection and shifts);
//     - a speed bound in units of sqrt(2 g H), from each case's physics.
//
// Usage
//     const auto& run = test::stabilityRun("wedge", {"-coarsen", "2"});
//     test::checkStableRun(run);
//     test::checkNoParticleLost(run);

#include "StabilityRun.hpp"

#include <catch2/catch.hpp>

namespace mps::test {

constexpr scalar pairDistanceFloor = 0.3;       // in l0: the paper's collisionCoeffs rmin
constexpr scalar meanDensityErrorBound = 0.05;  // |n* - n0| / n0, interior mean over the run
constexpr scalar energyGainTolerance = 0.02;    // of the initial total energy

inline void checkStableRun(const StabilityRun& run)
{
    INFO(run.logTail());
    REQUIRE(run.exitCode == 0);
    REQUIRE(!run.columns.empty());
    CHECK(run.allFinite());
    CHECK(run.min("minPairDistance") >= pairDistanceFloor);
    CHECK(run.count("pressureConverged", 0) == 0);
    CHECK(run.mean("densityDeviation") <= meanDensityErrorBound);
}

// Outflow through the domain's open faces (a splash over an open tank) is by design.
inline void checkNoParticleLost(const StabilityRun& run)
{
    REQUIRE(!run.columns.empty());
    CHECK(run.max("removed") - run.max("outflow") == 0);
}

inline void checkNoEnergyGain(const StabilityRun& run)
{
    REQUIRE(!run.columns.empty());
    CHECK(run.max("energyChange") <= energyGainTolerance);
}

inline void checkSpeedBound(const StabilityRun& run, scalar bound)
{
    REQUIRE(!run.columns.empty());
    CHECK(run.max("speedRatio") <= bound);
}

// Every bound of an unforced violent flow (dam breaks, collisions, drops): stable, nothing
// lost, no energy gain, no particle faster than 2 sqrt(2 g H).
inline void checkUnforcedFlowBounds(const StabilityRun& run)
{
    checkStableRun(run);
    checkNoParticleLost(run);
    checkNoEnergyGain(run);
    checkSpeedBound(run, 2);
}

} // namespace mps::test
