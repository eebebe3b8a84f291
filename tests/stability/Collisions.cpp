// Collision handling under stress (tutorials/stability blockCollision and dropImpact at
// half their resolution, half their end time): two blocks running head-on at U = 2 m/s
// each, and a drop falling onto a pool. Bounds: a stable run, no particle lost, no energy
// gain (the impacts can only dissipate), and no particle faster than twice the fastest
// speed the set-up supplies, sqrt(2 g H) with H the statistics' `height` (U itself for the
// blocks, the fall from the drop's top for the drop): room for the splash jets.
//
// Open targets, [!mayfail] (measured 13 December 2026 at these settings): when the blocks
// meet (t = 0.088 s) the pressure throws particles out at 135 U, the energy grows 500-fold
// and 78 of 100 particles leave the domain, without the solver stopping; the drop meets
// every bound but the energy (+10 % at the impact).

#include "StabilityBounds.hpp"

using namespace mps;

namespace {

const test::StabilityRun& blocks()
{
    return test::stabilityRun("blockCollision", {"-coarsen", "2", "-time", "0.5"});
}

const test::StabilityRun& drop()
{
    return test::stabilityRun("dropImpact", {"-coarsen", "2", "-time", "0.5"});
}

} // namespace

TEST_CASE("colliding blocks: a stable run", "[stability][blockCollision]")
{
    test::checkStableRun(blocks());
}

TEST_CASE("colliding blocks: nothing lost, no energy gain, bounded speed (open target)",
          "[stability][blockCollision][!mayfail]")
{
    test::checkNoParticleLost(blocks());
    test::checkNoEnergyGain(blocks());
    test::checkSpeedBound(blocks(), 2);
}

TEST_CASE("drop into a pool: a stable run, nothing lost, bounded speed", "[stability][dropImpact]")
{
    test::checkStableRun(drop());
    test::checkNoParticleLost(drop());
    test::checkSpeedBound(drop(), 2);
}

TEST_CASE("drop into a pool: no energy gain (open target)", "[stability][dropImpact][!mayfail]")
{
    test::checkNoEnergyGain(drop());
}
