// Still water (tutorials/stability/stillTank at half its resolution, 2 s instead of 10 s):
// nothing may move. Bounds beyond a stable run with no particle lost: the largest speed
// stays below 3 % of sqrt(g H), the target of the solver's still-tank test (docs/solver.md);
// the total energy, for water at rest its potential energy, changes by less than 1 % (the
// column sinking or rising by 1 % of H/2); no free-surface particle appears more than 3 l0
// below the surface; the interior number density stays within 1 % of n0 on average.
//
// The default method meets every bound (measured 21 December 2026, 07:28 UTC, commit
// a15678c, at these settings): nothing lost, the fastest particle 6.1 mm/s in the first
// steps (t = 0.007 s) and below 1.5 mm/s from 1 s on (bound 42 mm/s), the energy within 0
// and +0.05 % of the start, no surface particle deep in the water, mean interior density
// error 0.06 %.

#include "StabilityBounds.hpp"

#include <cmath>

using namespace mps;

TEST_CASE("still water: stable, nothing lost, at rest, level surface, n near n0", "[stability][stillTank]")
{
    const auto& run = test::stabilityRun("stillTank", {"-coarsen", "2", "-time", "0.2"});
    test::checkStableRun(run);
    test::checkNoParticleLost(run);
    const scalar speedBound = 0.03 * std::sqrt(9.81 * run.header.at("height"));
    INFO("max speed " << run.max("maxSpeed") << " m/s, bound " << speedBound << " m/s");
    CHECK(run.max("maxSpeed") <= speedBound);
    CHECK(std::abs(run.min("energyChange")) <= 0.01);
    CHECK(run.max("energyChange") <= 0.01);
    CHECK(run.max("deepSurface") == 0);
    CHECK(run.mean("densityDeviation") <= 0.01);
}
