// The time step (tutorials/stability fineResolution and largeCourant). A small dam break at
// the largest step the CFL rule allows (maxCo 0.5), at l0 = 0.005 m (half the other cases'
// l0), must keep the dam-break bounds (DamBreak.cpp). Forced to maxCo 5, the solver must
// stop with its fatal report naming time and step, leave no partly written time folder,
// and every time folder it wrote must hold finite values only.
//
// Open targets, [!mayfail] (measured 13 December 2026): at maxCo 0.5 nine particles are
// lost, the energy grows 2.2 % and the fastest particle reaches 3.8 sqrt(2 g H). At maxCo 5
// the solver used to run to the end writing garbage (speeds of 470 m/s by step 18, 193 of
// 200 particles lost); its runaway check now stops it at step 8, when 48 of the 200 particles
// have left the domain or outrun 10 sqrt(2 g h) = 34 m/s. With the stabilised set
// (etc/caseDicts/stabilised) the maxCo 0.5 run loses nothing and gains no energy (-0.03 %,
// 22:20 UTC); its fastest particle, 1.65 sqrt(2 g H) today and 1.3 to 2.0 with maxCo or
// the relaxation 10 to 20 % either way (which splash is fastest is chaotic; 2.2 at full
// resolution), stays an open target.

#include "StabilityBounds.hpp"

#include "core/Case.hpp"
#include "core/TimeFolder.hpp"

using namespace mps;

namespace {

const test::StabilityRun& fine(const std::string& settings = "")
{
    return test::stabilityRun("fineResolution", {"-coarsen", "2", "-time", "1"}, settings);
}

} // namespace

TEST_CASE("a dam break at maxCo 0.5: a stable run", "[stability][fineResolution]")
{
    test::checkStableRun(fine());
}

TEST_CASE("a dam break at maxCo 0.5: nothing lost, no energy gain, bounded speed (open target)",
          "[stability][fineResolution][!mayfail]")
{
    test::checkNoParticleLost(fine());
    test::checkNoEnergyGain(fine());
    test::checkSpeedBound(fine(), 2);
}

TEST_CASE("a dam break at maxCo 0.5, stabilised set: stable, nothing lost, no energy gain",
          "[stability][fineResolution][stabilised]")
{
    test::checkStableRun(fine("stabilised"));
    test::checkNoParticleLost(fine("stabilised"));
    test::checkNoEnergyGain(fine("stabilised"));
}

TEST_CASE("a dam break at maxCo 0.5, stabilised set: bounded speed (open target)",
          "[stability][fineResolution][stabilised][!mayfail]")
{
    test::checkSpeedBound(fine("stabilised"), 2);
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
