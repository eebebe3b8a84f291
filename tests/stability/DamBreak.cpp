// Violent unforced flows (tutorials/stability damBreak to t sqrt(g/H) = 10 and wedge to 5,
// at half their resolution): the surge hits the far wall, runs up and overturns; in the
// wedge case it first meets a sharp obstacle. Bounds: a stable run, no particle lost, no
// energy gain, and no particle faster than 2 sqrt(2 g H): the front moves at 2 sqrt(g H)
// (Ritter's solution) = 1.41 sqrt(2 g H), a particle falling from the top of the column
// gains sqrt(2 g H), and the factor 2 leaves room for the jets of the impact.
//
// With the stabilised set (etc/caseDicts/stabilised) both cases meet every bound (measured
// 13 December 2026: damBreak nothing lost, energy +0.23 %, 1.21 sqrt(2 g H); wedge nothing
// lost, +0.23 %, 1.71 sqrt(2 g H)). With the paper's schemes, as committed, these are open
// targets, [!mayfail]: damBreak loses 5 particles (the first through the corner of the far
// wall at the impact), gains 16 % energy and reaches 3.1 sqrt(2 g H); the wedge case loses
// 8 particles, gains 300 % energy and reaches 19 sqrt(2 g H).

#include "StabilityBounds.hpp"

using namespace mps;

namespace {

const test::StabilityRun& damBreak(const std::string& settings = "")
{
    return test::stabilityRun("damBreak", {"-coarsen", "2", "-time", "1"}, settings);
}

const test::StabilityRun& wedge(const std::string& settings = "")
{
    return test::stabilityRun("wedge", {"-coarsen", "2", "-time", "0.5"}, settings);
}

void checkAllBounds(const test::StabilityRun& run)
{
    test::checkNoParticleLost(run);
    test::checkNoEnergyGain(run);
    test::checkSpeedBound(run, 2);
}

} // namespace

TEST_CASE("dam break: a stable run through impact and run-up", "[stability][damBreak]")
{
    test::checkStableRun(damBreak());
}

TEST_CASE("dam break: nothing lost, no energy gain, bounded speed (open target)",
          "[stability][damBreak][!mayfail]")
{
    checkAllBounds(damBreak());
}

TEST_CASE("dam break over a wedge: a stable run", "[stability][wedge]")
{
    test::checkStableRun(wedge());
}

TEST_CASE("dam break over a wedge: nothing lost, no energy gain, bounded speed (open target)",
          "[stability][wedge][!mayfail]")
{
    checkAllBounds(wedge());
}

TEST_CASE("dam break, stabilised set: stable, nothing lost, no energy gain, bounded speed",
          "[stability][damBreak][stabilised]")
{
    test::checkStableRun(damBreak("stabilised"));
    checkAllBounds(damBreak("stabilised"));
}

TEST_CASE("dam break over a wedge, stabilised set: stable, nothing lost, no energy gain, "
          "bounded speed", "[stability][wedge][stabilised]")
{
    test::checkStableRun(wedge("stabilised"));
    checkAllBounds(wedge("stabilised"));
}
