// Violent unforced flows (tutorials/stability damBreak to t sqrt(g/H) = 10 and wedge to 5,
// at half their resolution; damBreak3D, the same in 3D, through the impact and the run-up):
// the surge hits the far wall, runs up and overturns; in the wedge case it first meets a
// sharp obstacle. Bounds: a stable run, no particle lost, no
// energy gain, and no particle faster than 2 sqrt(2 g H): the front moves at 2 sqrt(g H)
// (Ritter's solution) = 1.41 sqrt(2 g H), a particle falling from the top of the column
// gains sqrt(2 g H), and the factor 2 leaves room for the jets of the impact.
//
// With the stabilised set (etc/caseDicts/stabilised) the dam break meets every bound
// (measured 13 December 2026, 22:20 UTC: nothing lost, energy -0.00 %, 1.24 sqrt(2 g H))
// and the wedge does too at this resolution (nothing lost, -0.00 %, 1.43 sqrt(2 g H); 1.2
// to 1.95 with maxCo or the relaxation 10 to 20 % either way), but at full resolution its
// fastest particle reaches 2.4 to 2.8 sqrt(2 g H) where the surge meets the tip, so the
// wedge's speed stays an open target, [!mayfail]. With the paper's schemes, as committed,
// these are open targets too: damBreak loses 6 particles, gains 17 % energy and reaches
// 3.2 sqrt(2 g H); the wedge case loses none but gains 34 % and reaches 3.7 sqrt(2 g H).

#include "StabilityBounds.hpp"

using namespace mps;

namespace {

const test::StabilityRun& damBreak(const std::string& settings = "")
{
    return test::stabilityRun("damBreak", {"-coarsen", "2", "-time", "1"}, settings);
}

// 3D at l0 = 0.025 (6 particles across the tank's 0.15 m): the defaults through the impact
// (0.525 s), the stabilised set through the run-up (0.7 s), to keep CI within its time.
const test::StabilityRun& damBreak3D(const std::string& settings = "")
{
    return test::stabilityRun("damBreak3D", {"-coarsen", "2", "-time", settings.empty() ? "0.3" : "0.4"},
                              settings);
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

// Issue 16: standard MPS codes run this case without shifting, so must the default method.
// Measured 20 December 2026 at the case's l0 = 0.01: the run blows up at t = 0.08 s (120
// particles thrown out).
TEST_CASE("dam break without shifting: nothing lost to 0.6 s (open target)",
          "[stability][damBreak][noShifting][!mayfail]")
{
    const auto& run = test::stabilityRun("damBreak", {"-time", "0.342857", "-without", "shifting"});
    test::checkStableRun(run);
    test::checkNoParticleLost(run);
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

TEST_CASE("dam break over a wedge, stabilised set: stable, nothing lost, no energy gain",
          "[stability][wedge][stabilised]")
{
    test::checkStableRun(wedge("stabilised"));
    test::checkNoParticleLost(wedge("stabilised"));
    test::checkNoEnergyGain(wedge("stabilised"));
}

TEST_CASE("dam break over a wedge, stabilised set: bounded speed (open target)",
          "[stability][wedge][stabilised][!mayfail]")
{
    test::checkSpeedBound(wedge("stabilised"), 2);
}

TEST_CASE("3D dam break: a stable run through the impact", "[stability][damBreak3D][3D]")
{
    test::checkStableRun(damBreak3D());
}

TEST_CASE("3D dam break: nothing lost, no energy gain, bounded speed (open target)",
          "[stability][damBreak3D][3D][!mayfail]")
{
    checkAllBounds(damBreak3D());
}

TEST_CASE("3D dam break, stabilised set: stable, nothing lost, no energy gain, bounded speed",
          "[stability][damBreak3D][3D][stabilised]")
{
    test::checkStableRun(damBreak3D("stabilised"));
    checkAllBounds(damBreak3D("stabilised"));
}
