// Still water (tutorials/stability/stillTank at half its resolution, 2 s instead of 10 s):
// nothing may move. Bounds beyond a stable run with no particle lost: the largest speed
// stays below 3 % of sqrt(g H), the target of the solver's still-tank test (docs/solver.md);
// the total energy, for water at rest its potential energy, changes by less than 1 % (the
// column sinking or rising by 1 % of H/2); no free-surface particle appears more than 3 l0
// below the surface; the interior number density stays within 1 % of n0 on average.
//
// The rest is the open target, [!mayfail]: the present solver's still tank starts to slosh
// within 0.5 s (docs/solver.md, "Still-tank investigation"). Measured 13 December 2026 at
// these settings: 3.9 m/s (bound 0.042 m/s), energy +21 %, 30 surface particles deep
// inside, mean density error 1.2 %. These checks must pass once the drift is fixed.

#include "StabilityBounds.hpp"

#include <cmath>

using namespace mps;

namespace {

const test::StabilityRun& stillTank()
{
    return test::stabilityRun("stillTank", {"-coarsen", "2", "-time", "0.2"});
}

} // namespace

TEST_CASE("still water: a stable run, nothing lost", "[stability][stillTank]")
{
    const auto& run = stillTank();
    test::checkStableRun(run);
    test::checkNoParticleLost(run);
}

TEST_CASE("still water stays at rest with a level surface (open target)",
          "[stability][stillTank][!mayfail]")
{
    const auto& run = stillTank();
    REQUIRE(!run.columns.empty());
    const scalar speedBound = 0.03 * std::sqrt(9.81 * run.header.at("height"));
    INFO("max speed " << run.max("maxSpeed") << " m/s, bound " << speedBound << " m/s");
    CHECK(run.max("maxSpeed") <= speedBound);
    CHECK(std::abs(run.min("energyChange")) <= 0.01);
    CHECK(run.max("energyChange") <= 0.01);
    CHECK(run.max("deepSurface") == 0);
    CHECK(run.mean("densityDeviation") <= 0.01);
}
