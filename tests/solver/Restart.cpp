// A run stopped at t1 and restarted to t2 ends in the state of an uninterrupted run to t2,
// bit for bit:
// with the default neighbour search (a Verlet list, rebuilt from scratch at the restart)
// and the default method, with the paper's set, with a time-dependent frame
// acceleration, with walls moving as a rigid body or floating, in binary and in ascii time folders, with either Courant speed, and in 3D;
// and with the same runaway limit.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

using namespace mps;

namespace {

// The log line giving the runaway limits.
std::string runawayLine(const std::string& log)
{
    const auto start = log.find("Runaway limits:");
    return start == std::string::npos ? "" : log.substr(start, log.find('\n', start) - start);
}

// Runs `files` once to 0.06 s and once to 0.03 s, then on to 0.06 s from the written
// 0.03 folder, and compares the two states at 0.06 s.
void checkRestart(const std::string& run, test::CaseFiles files, const ParticleFields& initial, scalar l0)
{
    const auto once = test::scratchCase("restart-once-" + run);
    files.text["system/controlDict"] += "endTime 0.06;\nwriteInterval 0.03;\nmaxDeltaT 0.01;\n";
    files.write(once, initial);
    const auto uninterrupted = test::runTool("mpsSolve", once);
    INFO(uninterrupted.log);
    REQUIRE(uninterrupted.exitCode == 0);

    const auto split = test::scratchCase("restart-split-" + run);
    files.text["system/controlDict"] += "endTime 0.03;\n";
    files.write(split, initial);
    REQUIRE(test::runTool("mpsSolve", split).exitCode == 0);
    REQUIRE(std::filesystem::exists(split / "0.03"));
    REQUIRE_FALSE(std::filesystem::exists(split / "0.06"));
    files.text["system/controlDict"] += "endTime 0.06;\n";
    Dictionary::parse(files.text["system/controlDict"], "controlDict")
        .writeFile(split / "system" / "controlDict", "dictionary", "controlDict");
    const auto second = test::runTool("mpsSolve", split);
    INFO(second.log);
    REQUIRE(second.exitCode == 0);
    CHECK(second.log.find("Starting from time 0.03") != std::string::npos);
    // The default runaway limit is the one of the start at rest, not one from the moving
    // state of the restart.
    CHECK(runawayLine(second.log) == runawayLine(uninterrupted.log));

    const ParticleFields a = readTimeFolder(Case(once), "0.06");
    const ParticleFields b = readTimeFolder(Case(split), "0.06");
    REQUIRE(a.size() == b.size());
    // Bit for bit: the restarted run repeats every operation of the uninterrupted one.
    scalar largestMove = 0;
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        largestMove = std::max(largestMove, (a.position()[i] - initial.position()[i]).norm());
        differing += a.position()[i] != b.position()[i] || a.U()[i] != b.U()[i] || a.p()[i] != b.p()[i];
    }
    CHECK(differing == 0);
    CHECK(largestMove > 0.1 * l0);  // the comparison is not of two resting states
    CHECK(readUniformTime(Case(once), "0.06").get<label>("index") ==
          readUniformTime(Case(split), "0.06").get<label>("index"));
}

// The paper's set (etc/caseDicts/paper) at the end of the case's three files.
void includePaperSet(test::CaseFiles& files)
{
    for (const std::string file : {"system/mpsSchemes", "constant/mpsModels", "system/controlDict"}) {
        const std::string name = std::filesystem::path(file).filename().string();
        files.text[file] += "#includeEtc \"caseDicts/paper/" + name + "\"\n";
    }
}

// A small collapsing column, so that the state changes quickly.
test::TankSpec collapsingColumn()
{
    test::TankSpec spec;
    spec.tankColumns = 12;
    spec.fluidColumns = 6;
    spec.fluidRows = 10;
    spec.tankRows = 14;
    return spec;
}

} // namespace

TEST_CASE("restart from a written time equals an uninterrupted run", "[solver][restart]")
{
    const test::TankSpec spec = collapsingColumn();
    ParticleFields initial = test::makeTank(spec);
    // The column's halves squeeze together at 1 m/s each, so that the fastest approach
    // (2 m/s) sets the step with courantSpeed approach: a restart must find it at once.
    for (std::size_t i = 0; i < initial.size(); ++i) {
        if (initial.isFluid(i)) {
            initial.U()[i].x() = initial.position()[i].x() < 0.5 * spec.fluidColumns * spec.l0 ? 1.0 : -1.0;
        }
    }
    const std::string courantSpeed = GENERATE(as<std::string>{}, "particle", "approach");
    INFO("courantSpeed " << courantSpeed);
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "courantSpeed " + courantSpeed + ";\n";
    checkRestart(courantSpeed, files, initial, spec.l0);
}

TEST_CASE("restart with the defaults, the paper's set, a moving frame and both write formats",
          "[solver][restart]")
{
    const test::TankSpec spec = collapsingColumn();
    const ParticleFields initial = test::makeTank(spec);
    test::CaseFiles files(spec);
    // The defaults: smallCellVerlet, the default method, two-level PCG with its default tolerance.
    files.text["system/mpsSchemes"] = "";
    files.text["system/mpsSolution"] = "pressure { }\n";

    SECTION("defaults, binary time folders")
    {
        checkRestart("defaults", files, initial, spec.l0);
    }
    SECTION("defaults, ascii time folders at 17 digits (every double round-trips)")
    {
        files.text["system/controlDict"] += "writeFormat ascii;\nwritePrecision 17;\n";
        checkRestart("ascii", files, initial, spec.l0);
    }
    SECTION("the paper's set")
    {
        includePaperSet(files);
        checkRestart("paper", files, initial, spec.l0);
    }
    SECTION("a sinusoidal frame acceleration: the forcing continues in phase")
    {
        files.text["constant/mpsModels"] = "models (gravity frameAcceleration shifting collision);\n"
                                           "frameAccelerationCoeffs { motion sinusoidal; amplitude (0.05 0 0); "
                                           "omega 10; }\n";
        checkRestart("frame", files, initial, spec.l0);
    }
    SECTION("the tank rocking and sliding as a rigid body: its walls continue from their reference positions")
    {
        files.text["constant/mpsModels"] = "models (gravity rigidBodies shifting collision);\n"
                                           "rigidBodiesCoeffs { tank { shapes (tank); motion sinusoidal; "
                                           "amplitude (0.02 0.01 0); angleAmplitude 8; origin (0.06 0 0); "
                                           "omega 20; } }\n";
        checkRestart("rigidBodies", files, initial, spec.l0);
    }
    SECTION("the tank floating (falling with its water, tipped by it): its state continues from uniform/time")
    {
        // With viscosity, so that the water's viscous force on the walls (a particle field)
        // is part of the restart too.
        files.text["constant/physicalProperties"] = "rho 1000;\nnu 1e-3;\n";
        files.text["constant/mpsModels"] = "models (gravity rigidBodies laminarViscosity shifting collision);\n"
                                           "rigidBodiesCoeffs { tank { shapes (tank); motion floating; "
                                           "density 3000; centreOfMass (0.09 0.05 0); } }\n";
        checkRestart("floating", files, initial, spec.l0);
        const auto once = test::scratchCase("restart-once-floating");
        const auto split = test::scratchCase("restart-split-floating");
        CHECK(readUniformTime(Case(once), "0.06").subDict("rigidBodies").toString() ==
              readUniformTime(Case(split), "0.06").subDict("rigidBodies").toString());
        CHECK(readUniformTime(Case(once), "0.06").subDict("rigidBodies").subDict("tank").found("centre"));
    }
}

TEST_CASE("restart in 3D equals an uninterrupted run", "[solver][restart][3D]")
{
    test::TankSpec spec = collapsingColumn();
    spec.tankDepth = 4;  // walls front and back; the column fills the depth
    const ParticleFields initial = test::makeTank(spec);
    test::CaseFiles files(spec);
    REQUIRE(files.lattice.dimension == 3);
    files.text["system/mpsSchemes"] = "";
    files.text["system/mpsSolution"] = "pressure { }\n";

    SECTION("the defaults")
    {
        checkRestart("3D-defaults", files, initial, spec.l0);
    }
    SECTION("the paper's set (the covered sphere)")
    {
        includePaperSet(files);
        checkRestart("3D-paper", files, initial, spec.l0);
    }
}
