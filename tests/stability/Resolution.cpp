// The time step (tutorials/stability fineResolution and largeCourant). A small dam break at
// the largest step the CFL rule allows (maxCo 0.5), at l0 = 0.005 m (half the other cases'
// l0), must keep the dam-break bounds (DamBreak.cpp). Forced to maxCo 5, the solver must
// stop with its fatal report naming time and step, leave no partly written time folder,
// and every time folder it wrote must hold finite values only.
//
// The default method keeps the dam-break bounds at maxCo 0.5 (measured 21 December 2026,
// 07:28 UTC, commit a15678c): nothing lost, the energy at most 0.31 % above the start, the
// fastest particle 1.61 sqrt(2 g H) (1.47 to 1.83 with maxCo 0.4 to 0.6, maxDeltaT 0.8 ms,
// the relaxation 0.04 or 0.06, or the allPairs or cellLinked search). At maxCo 5 the
// runaway check stops the run at step 6 (t = 0.086 s), when 36 of the 200 particles have
// left the domain or outrun 10 sqrt(2 g h).

#include "StabilityBounds.hpp"

#include "core/Case.hpp"
#include "core/TimeFolder.hpp"

using namespace mps;

namespace {

const test::StabilityRun& fine()
{
    return test::stabilityRun("fineResolution", {"-coarsen", "2", "-time", "1"});
}

} // namespace

TEST_CASE("a dam break at maxCo 0.5: stable, nothing lost, no energy gain, bounded speed",
          "[stability][fineResolution]")
{
    test::checkStableRun(fine());
    test::checkNoParticleLost(fine());
    test::checkNoEnergyGain(fine());
    test::checkSpeedBound(fine(), 2);
}

TEST_CASE("at maxCo 5 the solver writes only finite time folders", "[stability][largeCourant]")
{
    const auto& run = test::stabilityRun("largeCourant", {});
    bool partial = false;
    for (const auto& entry : std::filesystem::directory_iterator(run.root)) {
        partial = partial || entry.path().extension() == ".writing";
    }
    CHECK_FALSE(partial);
    const Case simulationCase(run.root);
    for (const auto& time : simulationCase.times()) {
        const ParticleFields fields = readTimeFolder(simulationCase, time.name);
        std::size_t nonFinite = 0;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            nonFinite += !fields.position()[i].allFinite() || !fields.U()[i].allFinite() ||
                         !std::isfinite(fields.p()[i]);
        }
        INFO("time folder " << time.name);
        CHECK(nonFinite == 0);
    }
}

TEST_CASE("at maxCo 5 the solver stops with a fatal report", "[stability][largeCourant]")
{
    const auto& run = test::stabilityRun("largeCourant", {});
    INFO(run.logTail());
    CHECK(run.exitCode == 0);  // the case's Allrun succeeds only when mpsSolve stopped as it must
    CHECK_THAT(run.log, Catch::Contains("--> FATAL ERROR"));
    CHECK_THAT(run.log, Catch::Contains("time") && Catch::Contains("step"));
}
