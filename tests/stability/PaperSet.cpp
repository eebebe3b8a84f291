// The paper's method exactly as written (etc/caseDicts/paper: Eq. (3) with ECS at full
// strength, no compressibility term, negative pressures kept, the plain gradient of Eq. (7),
// Neumann walls, the covered circle, a 4 l0 Laplacian, the Courant number of the fastest
// particle, shifting that leaves the velocity as it is) on two of the suite's cases at half
// resolution. The set overrides every entry in which the default method differs from the
// paper, so these runs do not depend on the defaults. What it does, measured 21 December
// 2026: the dam break and still water both blow up within the first ten steps (94 of 450
// particles out by t = 0.0069 s, step 9, and 58 of 200 by t = 0.0067 s, step 8). The tests
// record that the solver catches it: the run stops with a fatal report naming the time and
// step, and what it wrote before is finite. Single entries added after the set delay the
// dam break's blow-up: clamping negative pressures (the default's) to t = 0.84 s (step
// 4834), Koshizuka & Oka's minimum-pressure gradient to step 26 (t = 0.019 s), the
// default's hydrostatic minimum-pressure gradient to step 28 (t = 0.020 s).

#include "StabilityBounds.hpp"

#include <regex>

using namespace mps;

namespace {

void checkCaughtBlowUp(const test::StabilityRun& run)
{
    INFO(run.logTail());
    CHECK(run.exitCode != 0);
    CHECK(std::regex_search(run.log, std::regex("FATAL ERROR: .* run away by time [0-9.e-]+, step [0-9]+")));
    REQUIRE(!run.columns.empty());
    CHECK(run.allFinite());
}

} // namespace

TEST_CASE("dam break, the paper's set as written: the blow-up is caught and reported",
          "[stability][damBreak][paper]")
{
    checkCaughtBlowUp(test::stabilityRun("damBreak", {"-coarsen", "2", "-time", "1"}, "paper"));
}

TEST_CASE("still water, the paper's set as written: the blow-up is caught and reported",
          "[stability][stillTank][paper]")
{
    checkCaughtBlowUp(test::stabilityRun("stillTank", {"-coarsen", "2", "-time", "0.2"}, "paper"));
}
