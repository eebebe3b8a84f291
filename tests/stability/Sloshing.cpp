// Sloshing at resonance in a closed tank (tutorials/stability/sloshing at half its
// resolution, three forcing periods): the water hits the roof. The forcing feeds energy in,
// so there is no energy bound. Bounds: a stable run, no particle lost (the tank is closed),
// and no particle faster than twice what falling from the roof to the bed gives
// (sqrt(2 g 0.3 m) = 2.43 m/s) plus the tank's own speed amplitude A w = 0.26 m/s: in
// units of sqrt(2 g h), h the still depth 0.12 m, 2 (2.43 + 0.26) / 1.53 = 3.5.
//
// The default method meets every bound (measured 21 December 2026, 07:28 UTC, commit
// a15678c, at these settings): nothing lost, the fastest particle at 1.80 sqrt(2 g h); the
// energy the forcing feeds in reaches 50 % of the initial energy within the three periods.

#include "StabilityBounds.hpp"

using namespace mps;

TEST_CASE("resonant sloshing against the roof: stable, nothing lost, bounded speed", "[stability][sloshing]")
{
    const auto& run = test::stabilityRun("sloshing", {"-coarsen", "2", "-time", "0.25"});
    test::checkStableRun(run);
    test::checkNoParticleLost(run);
    test::checkSpeedBound(run, 3.5);
}
