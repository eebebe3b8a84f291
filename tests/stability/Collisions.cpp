// Collision handling under stress (tutorials/stability blockCollision and dropImpact at
// half their resolution, half their end time): two blocks running head-on at U = 2 m/s
// each, and a drop falling onto a pool. Bounds: a stable run, no particle lost, no energy
// gain (the impacts can only dissipate), and no particle faster than twice the fastest
// speed the set-up supplies, sqrt(2 g H) with H the statistics' `height` (U itself for the
// blocks, the fall from the drop's top for the drop): room for the splash jets.
//
// Open targets, [!mayfail] (measured 13 December 2026, 19:40 UTC, at these settings): when
// the blocks meet (t = 0.088 s) the pressure throws particles out at 12 U (over the open
// top: outflow, not lost) and the energy grows fourfold; the drop meets every bound but the energy (+6 % at the impact). With the
// stabilised set (etc/caseDicts/stabilised) the drop meets every bound (measured 13 December
// 2026, 22:20 UTC: nothing lost, energy -0.00 %, 0.86 sqrt(2 g H)), and the blocks lose
// nothing, gain no energy (+0.00 %) and keep a mean density error of 3.3 %; their fastest
// particle, 1.93 U today, stays an open target: the jet where the two fronts close is 1.8
// to 1.95 U at this resolution with maxCo or the relaxation 10 to 20 % either way (1.9 to
// 2.3 U with the set's earlier 4 l0 Laplacian), and 3.1 U at full resolution. (Before the set's Courant
// number counted the approach of two fronts, they were squeezed within one step and the
// energy grew 6 to 10 %; before the set's walls stopped only the approach across them,
// the sliding blocks were kicked at the start.)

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

TEST_CASE("colliding blocks, stabilised set: a stable run, nothing lost, no energy gain",
          "[stability][blockCollision][stabilised]")
{
    test::checkStableRun(blocks("stabilised"));
    test::checkNoParticleLost(blocks("stabilised"));
    test::checkNoEnergyGain(blocks("stabilised"));
}

TEST_CASE("colliding blocks, stabilised set: bounded speed (open target)",
          "[stability][blockCollision][stabilised][!mayfail]")
{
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
