// Each stabilising model switched on and off shows the effect it is there for, measured by
// the solverStatistics function object: collision keeps approaching particles apart,
// without shifting the dam break's particles collapse and blow up, and density error compensation
// speeds up the return of a compressed block to n0.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <limits>

using namespace mps;

namespace {

struct Statistics {
    int exitCode = -1;
    std::string log;
    scalar minPairDistance = std::numeric_limits<scalar>::max();  // over the run, in l0
    scalar finalDensityDeviation = 0;
    scalar meanDensityDeviation = 0;
};

// Runs the case and reads postProcessing/statistics/0/solverStatistics.dat (as far as the
// run got).
Statistics runWithStatistics(const std::string& name, test::CaseFiles files, const ParticleFields& initial)
{
    const auto root = test::scratchCase(name);
    files.text["system/controlDict"] += "functions { statistics { type solverStatistics; } }\n";
    files.write(root, initial);
    const auto run = test::runTool("mpsSolve", root);
    std::ifstream in(root / "postProcessing" / "statistics" / "0" / "solverStatistics.dat");
    REQUIRE(in);
    Statistics result;
    result.exitCode = run.exitCode;
    result.log = run.tail(2000);
    std::string line;
    int rows = 0;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        std::istringstream row(line);
        scalar time, step, deltaT, particles, freeSurface, maxSpeed, maxPressure, minPair, deviation;
        row >> time >> step >> deltaT >> particles >> freeSurface >> maxSpeed >> maxPressure >> minPair >> deviation;
        result.minPairDistance = std::min(result.minPairDistance, minPair);
        result.finalDensityDeviation = deviation;
        result.meanDensityDeviation += deviation;
        ++rows;
    }
    REQUIRE(rows > 0);
    result.meanDensityDeviation /= rows;
    std::filesystem::remove_all(root);
    return result;
}

void setModels(test::CaseFiles& files, const std::string& models)
{
    files.text["constant/mpsModels"] = "models (" + models + ");\n";
}

} // namespace

TEST_CASE("collision keeps two approaching particles apart", "[solver][models][collision]")
{
    // Two fluid particles in an empty tank, 2 l0 apart, closing at 2 m/s, no gravity; off
    // line by l0/50, so that without collision they pass close by rather than through the
    // same point (where every kernel weight, re/r - 1, is infinite).
    test::TankSpec spec;
    spec.tankColumns = 10;
    spec.tankRows = 10;
    spec.fluidColumns = 0;
    spec.fluidRows = 0;
    const ParticleFields fields =
        test::emptyTankWith(spec, {Vector(0.04, 0.05, 0), Vector(0.06, 0.0502, 0)}, {Vector(1, 0, 0), Vector(-1, 0, 0)});

    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.02;\nwriteInterval 0.02;\n";
    setModels(files, "collision");
    const Statistics with = runWithStatistics("collisionOn", files, fields);
    setModels(files, "");
    const Statistics without = runWithStatistics("collisionOff", files, fields);
    INFO("min pair distance / l0: with collision " << with.minPairDistance << ", without "
                                                  << without.minPairDistance);
    REQUIRE(with.exitCode == 0);
    REQUIRE(without.exitCode == 0);
    CHECK(with.minPairDistance > 0.85 * 0.9);  // rmin = 0.85 l0
    CHECK(without.minPairDistance < 0.1);     // nothing else stops isolated particles
}

// Issue 16: standard MPS codes run a dam break without shifting, and so must the default
// method. The collision at 0.85 l0 keeps the pairs apart without it (measured 0.71 l0 at
// the closest); shifting, which also undoes the approach of pairs closer than 0.99 l0 after
// the pressure step, keeps them nearer the lattice spacing still (0.85 l0).
TEST_CASE("without shifting the coarse dam break runs through the impact; shifting keeps pairs apart",
          "[solver][models][shifting]")
{
    const test::TankSpec spec = test::coarseDamBreak();
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.5;\nwriteInterval 0.5;\n";
    files.text["system/mpsSchemes"] += "domain { min (-0.2 -0.2 0); max (1.8 2.5 0); }\n";
    const ParticleFields initial = test::makeTank(spec);
    setModels(files, "gravity shifting collision");
    const Statistics with = runWithStatistics("shiftingOn", files, initial);
    setModels(files, "gravity collision");
    const Statistics without = runWithStatistics("shiftingOff", files, initial);
    INFO("min pair distance / l0: with shifting " << with.minPairDistance << ", without "
                                                 << without.minPairDistance << "\n" << without.log);
    REQUIRE(with.exitCode == 0);
    REQUIRE(without.exitCode == 0);
    CHECK_THAT(without.log, Catch::Contains("Particles removed (left the domain): 0,"));
    CHECK(without.minPairDistance > 0.6);
    CHECK(with.minPairDistance > without.minPairDistance + 0.1);
}

TEST_CASE("density error compensation pulls a compressed block back towards n0", "[solver][models][ecs]")
{
    // Still water laid out at 0.995 l0 (n about 1.5% above n0), with the still-water
    // settings: their weak density source (relaxation 0.01) lets the block relax over a
    // tenth of a second. (With the paper's relaxation 0.2 even this compression throws the
    // block apart in the first step.) ECS multiplies two small errors, so its share is small:
    // 0.3% faster here. Water's compressibility on p, not the default's softer term against
    // the pressure's mean: that term holds the start's compression pressure for its mean time
    // (0.1 s) and slows the relaxation this test isolates (final deviation 1.1 % instead of 0.7 %).
    test::TankSpec spec;
    test::TankSpec compressed = spec;
    compressed.l0 = 0.995 * spec.l0;
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.1;\nwriteInterval 0.1;\n";
    files.text["system/mpsSchemes"] += "wallBoundary neumannLayers;\ngradientCorrection yes;\n"
                                       "pressureEquation { relaxation 0.01; divergenceSource yes; "
                                       "compressibility 0.45e-9; compressibilityMeanTime 0; }\n";
    const ParticleFields initial = test::makeTank(compressed);
    const Statistics with = runWithStatistics("ecsOn", files, initial);
    files.text["system/mpsSchemes"] += "densityErrorCompensation no;\n";
    const Statistics without = runWithStatistics("ecsOff", files, initial);
    REQUIRE(with.exitCode == 0);
    REQUIRE(without.exitCode == 0);
    INFO("|n - n0|/n0 over 0.1 s, mean and final: with ECS " << with.meanDensityDeviation << ", "
         << with.finalDensityDeviation << "; without " << without.meanDensityDeviation << ", "
         << without.finalDensityDeviation);
    CHECK(with.finalDensityDeviation < 0.5 * 0.015);  // relaxed from about 1.4%
    CHECK(with.meanDensityDeviation < without.meanDensityDeviation);
    CHECK(with.finalDensityDeviation < without.finalDensityDeviation);
}
