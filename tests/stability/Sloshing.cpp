// Sloshing at resonance in a closed tank (tutorials/stability/sloshing at half its
// resolution, three forcing periods): the water hits the roof. The forcing feeds energy in,
// so there is no energy bound. Bounds: a stable run, no particle lost (the tank is closed),
// and no particle faster than twice what falling from the roof to the bed gives
// (sqrt(2 g 0.3 m) = 2.43 m/s) plus the tank's own speed amplitude A w = 0.26 m/s: in
// units of sqrt(2 g h), h the still depth 0.12 m, 2 (2.43 + 0.26) / 1.53 = 3.5.
//
// Open targets, [!mayfail] (measured 13 December 2026 at these settings): 4 particles leave
// through the walls and the fastest reaches 4.4 sqrt(2 g h). With the stabilised set
// (etc/caseDicts/stabilised) nothing is lost and the fastest stays at 1.17 sqrt(2 g h)
// (22:20 UTC; at full resolution and twelve periods 3.5, at the bound; docs/stability.md).

#include "StabilityBounds.hpp"

using namespace mps;

namespace {

const test::StabilityRun& sloshing(const std::string& settings = "")
{
    return test::stabilityRun("sloshing", {"-coarsen", "2", "-time", "0.25"}, settings);
}

} // namespace

TEST_CASE("resonant sloshing against the roof: a stable run", "[stability][sloshing]")
{
    test::checkStableRun(sloshing());
}

TEST_CASE("resonant sloshing: nothing lost, bounded speed (open target)",
          "[stability][sloshing][!mayfail]")
{
    test::checkNoParticleLost(sloshing());
    test::checkSpeedBound(sloshing(), 3.5);
}

TEST_CASE("resonant sloshing, stabilised set: stable, nothing lost, bounded speed",
          "[stability][sloshing][stabilised]")
{
    test::checkStableRun(sloshing("stabilised"));
    test::checkNoParticleLost(sloshing("stabilised"));
    test::checkSpeedBound(sloshing("stabilised"), 3.5);
}
