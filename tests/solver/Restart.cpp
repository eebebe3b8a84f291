// A run stopped at t1 and restarted to t2 ends in the state of an uninterrupted run to t2.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

using namespace mps;

TEST_CASE("restart from a written time equals an uninterrupted run", "[solver][restart]")
{
    test::TankSpec spec;
    spec.tankColumns = 12;
    spec.fluidColumns = 6;  // a small collapsing column, so that the state changes quickly
    spec.fluidRows = 10;
    spec.tankRows = 14;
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

    const auto once = test::scratchCase("restart-once-" + courantSpeed);
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.06;\nwriteInterval 0.03;\nmaxDeltaT 0.01;\ncourantSpeed " + courantSpeed + ";\n";
    files.write(once, initial);
    REQUIRE(test::runTool("mpsSolve", once).exitCode == 0);

    const auto split = test::scratchCase("restart-split-" + courantSpeed);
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

    const ParticleFields a = readTimeFolder(Case(once), "0.06");
    const ParticleFields b = readTimeFolder(Case(split), "0.06");
    REQUIRE(a.size() == b.size());
    scalar largestMove = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        largestMove = std::max(largestMove, (a.position()[i] - initial.position()[i]).norm());
        CHECK((a.position()[i] - b.position()[i]).norm() <= 1e-12);
        CHECK((a.U()[i] - b.U()[i]).norm() <= 1e-10);
        CHECK(std::abs(a.p()[i] - b.p()[i]) <= 1e-8);
    }
    CHECK(largestMove > 0.1 * spec.l0);  // the comparison is not of two resting states
    CHECK(readUniformTime(Case(once), "0.06").get<label>("index") ==
          readUniformTime(Case(split), "0.06").get<label>("index"));
    std::filesystem::remove_all(once);
    std::filesystem::remove_all(split);
}
