// Violent unforced flows (tutorials/stability damBreak to t sqrt(g/H) = 10 and wedge to 5,
// at half their resolution; damBreak3D, the same in 3D, through the impact and the run-up):
// the surge hits the far wall, runs up and overturns; in the wedge case it first meets a
// sharp obstacle. Bounds: a stable run, no particle lost, no
// energy gain, and no particle faster than 2 sqrt(2 g H): the front moves at 2 sqrt(g H)
// (Ritter's solution) = 1.41 sqrt(2 g H), a particle falling from the top of the column
// gains sqrt(2 g H), and the factor 2 leaves room for the jets of the impact.
//
// The default method meets every bound at these settings (measured 21 December 2026,
// 07:28 UTC, commit a15678c): the dam break loses nothing, its energy never rises more than
// 0.006 % above the start (52 % below it at the end) and its fastest particle reaches 1.23
// sqrt(2 g H); the wedge loses nothing, +0.006 % at most, 1.77 sqrt(2 g H) (1.18 to 1.77
// with maxCo 0.16 to 0.24, maxDeltaT 0.8 ms, the relaxation 0.04 or 0.06, or the allPairs or
// cellLinked search); the 3D dam break (l0 = 0.025 m, to 0.7 s: impact and run-up) loses
// nothing, never rises above its start energy, and reaches 1.27 sqrt(2 g H).

#include "StabilityBounds.hpp"

using namespace mps;

namespace {

const test::StabilityRun& damBreak()
{
    return test::stabilityRun("damBreak", {"-coarsen", "2", "-time", "1"});
}

// 3D at l0 = 0.025 (6 particles across the tank's 0.15 m) through the impact and the
// run-up (0.7 s), to keep CI within its time.
const test::StabilityRun& damBreak3D()
{
    return test::stabilityRun("damBreak3D", {"-coarsen", "2", "-time", "0.4"});
}

const test::StabilityRun& wedge()
{
    return test::stabilityRun("wedge", {"-coarsen", "2", "-time", "0.5"});
}

} // namespace

TEST_CASE("dam break: stable, nothing lost, no energy gain, bounded speed", "[stability][damBreak]")
{
    test::checkUnforcedFlowBounds(damBreak());
}

// Issue 16: standard MPS codes run this case without shifting, so must the default method:
// the collision at 0.85 l0 (collisionCoeffs rmin) stops pairs closing in, which the
// corrected gradient does not repel. At the case's own l0 = 0.01, to 0.6 s (through the
// impact and the run-up), every bound of the shifted run.
TEST_CASE("dam break without shifting: stable, nothing lost to 0.6 s, no energy gain, bounded speed",
          "[stability][damBreak][noShifting]")
{
    test::checkUnforcedFlowBounds(
        test::stabilityRun("damBreak", {"-time", "0.342857", "-without", "shifting"}));
}

TEST_CASE("dam break over a wedge: stable, nothing lost, no energy gain, bounded speed", "[stability][wedge]")
{
    test::checkUnforcedFlowBounds(wedge());
}

TEST_CASE("3D dam break: stable, nothing lost, no energy gain, bounded speed", "[stability][damBreak3D][3D]")
{
    test::checkUnforcedFlowBounds(damBreak3D());
}
