// The paper's method exactly as written (etc/caseDicts/paper: Eq. (3) with ECS at full
// strength, no compressibility term, negative pressures kept, the plain gradient of Eq. (7),
// Neumann walls, the covered circle) on two of the suite's cases at half resolution.
// What it does, measured 20 December 2026: the dam break and still water both blow up within
// the first ten steps (94 of 450 and 58 of 200 particles thrown out by t = 0.007 s). The
// tests record that the solver catches it: the run stops with a fatal report naming the
// time and step, and what it wrote before is finite. Each ingredient the paper does not
// write down but the solver's defaults add (docs/solver.md) delays the blow-up: clamping
// negative pressures alone takes the dam break to t = 0.84 s, the minimum-pressure gradient
// alone to step 26.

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
