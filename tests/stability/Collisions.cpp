// Collision handling under stress (tutorials/stability blockCollision and dropImpact at
// half their resolution, half their end time): two blocks running head-on at U = 2 m/s
// each, and a drop falling onto a pool. Bounds: a stable run, no particle lost, no energy
// gain (the impacts can only dissipate), and no particle faster than twice the fastest
// speed the set-up supplies, sqrt(2 g H) with H the statistics' `height` (U itself for the
// blocks, the fall from the drop's top for the drop): room for the splash jets.
//
// Open targets, [!mayfail] (measured 13 December 2026 at these settings): when the blocks
// meet (t = 0.088 s) the pressure throws particles out at 12 U, the energy grows fourfold
// and 4 particles go through the walls; the drop meets every bound but the energy (+6 % at
// the impact). With the stabilised set (etc/caseDicts/stabilised) the drop meets every
// bound (nothing lost, energy +0.00 %, 0.99 sqrt(2 g H)); the blocks lose nothing, but
// their energy grows 6.4 % at the impact, their mean density error reaches 7.6 % and their
// fastest particle 2.27 U: open targets. (Until 18:00 UTC the set's shifting added dr/dt to
// the velocity and the drop gained 18 %.)

#include "StabilityBounds.hpp"

using namespace mps;

namespace {

const test::StabilityRun& blocks(const std::string& settings = "")
{
    return test::stabilityRun("blockCollision", {"-coarsen", "2", "-time", "0.5"}, settings);
}

const test::StabilityRun& drop(const std::string& settings = "")
{
    return test::stabilityRun("dropImpact", {"-coarsen", "2", "-time", "0.5"}, settings);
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

TEST_CASE("colliding blocks, stabilised set: nothing lost", "[stability][blockCollision][stabilised]")
{
    const auto& run = blocks("stabilised");
    INFO(run.logTail());
    REQUIRE(run.exitCode == 0);
    CHECK(run.allFinite());
    CHECK(run.min("minPairDistance") >= test::pairDistanceFloor);
    test::checkNoParticleLost(run);
}

TEST_CASE("colliding blocks, stabilised set: density, energy and speed (open target)",
          "[stability][blockCollision][stabilised][!mayfail]")
{
    test::checkStableRun(blocks("stabilised"));
    test::checkNoEnergyGain(blocks("stabilised"));
    test::checkSpeedBound(blocks("stabilised"), 2);
}

TEST_CASE("drop into a pool, stabilised set: a stable run, nothing lost, no energy gain, bounded speed",
          "[stability][dropImpact][stabilised]")
{
    test::checkStableRun(drop("stabilised"));
    test::checkNoParticleLost(drop("stabilised"));
    test::checkNoEnergyGain(drop("stabilised"));
    test::checkSpeedBound(drop("stabilised"), 2);
}
