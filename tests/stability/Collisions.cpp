// Collision handling under stress (tutorials/stability blockCollision and dropImpact at
// half their resolution, half their end time): two blocks running head-on at U = 2 m/s
// each, and a drop falling onto a pool. Bounds: a stable run, no particle lost, no energy
// gain (the impacts can only dissipate), and no particle faster than twice the fastest
// speed the set-up supplies, sqrt(2 g H) with H the statistics' `height` (U itself for the
// blocks, the fall from the drop's top for the drop): room for the splash jets.
//
// The default method meets every bound at these settings (measured 21 December 2026,
// 07:28 UTC, commit a15678c): the blocks lose nothing, gain no energy (it never rises above
// the start), keep a mean density error of 1.6 %, and their fastest particle, in the jet
// where the two fronts close, reaches 1.91 U (1.80 to 1.91 U with maxCo 0.16 to 0.24,
// maxDeltaT 0.8 ms, the relaxation 0.04 or 0.06, or the allPairs or cellLinked search: the
// suite's closest margin); the drop loses nothing, gains at most 0.04 % and reaches 0.87
// sqrt(2 g H).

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

TEST_CASE("colliding blocks: stable, nothing lost, no energy gain, bounded speed", "[stability][blockCollision]")
{
    test::checkUnforcedFlowBounds(blocks());
}

TEST_CASE("drop into a pool: stable, nothing lost, no energy gain, bounded speed", "[stability][dropImpact]")
{
    test::checkUnforcedFlowBounds(drop());
}
