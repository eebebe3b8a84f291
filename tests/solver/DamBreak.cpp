// A coarse dam break (Lobovsky's geometry at l0 = 0.02 m: a 0.6 x 0.3 m column in a 1.6 m
// tank) runs to t = 1 s without a non-finite value or a lost particle, and its surge reaches
// the right wall at t sqrt(g/H) between 2.2 and 2.7 (measured 21 December 2026 with the
// default method: 2.63). With the paper's single Neumann wall layer the surge pushes a
// particle through the right wall at the impact (t = 0.49 s) at this resolution.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

using namespace mps;

TEST_CASE("a coarse dam break runs to 1 s and its surge arrives on time", "[solver][damBreak]")
{
    const test::TankSpec spec = test::coarseDamBreak();
    const scalar H = spec.fluidRows * spec.l0;
    const scalar rightWall = spec.tankColumns * spec.l0;
    const auto root = test::scratchCase("damBreak");
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 1;\nwriteInterval 0.01;\n";
    // Room above the open tank for the run-up along the right wall: only a particle escaping
    // through a wall may leave this box.
    files.text["system/mpsSchemes"] += "domain { min (-0.2 -0.2 0); max (1.8 2.5 0); }\n";
    files.write(root, test::makeTank(spec));
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);
    CHECK(run.log.find("Particles removed (left the domain): 0, of which 0 through its open faces;") != std::string::npos);

    const Case damBreak(root);
    scalar arrival = -1;
    for (const auto& time : damBreak.times()) {
        const ParticleFields fields = readTimeFolder(damBreak, time.name);
        CHECK(std::count(fields.type().begin(), fields.type().end(), 0) ==
              spec.fluidColumns * spec.fluidRows);
        scalar front = 0;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (fields.isFluid(i)) {
                front = std::max(front, fields.position()[i].x());
            }
        }
        if (arrival < 0 && front > rightWall - spec.l0) {
            arrival = time.value;
        }
    }
    const scalar dimensionless = arrival * std::sqrt(9.81 / H);
    INFO("surge at the right wall at t = " << arrival << " s, t sqrt(g/H) = " << dimensionless);
    CHECK(dimensionless > 2.2);
    CHECK(dimensionless < 2.7);
    if (arrival > 0 && run.log.find("left the domain and is removed") == std::string::npos) {
        std::filesystem::remove_all(root);  // kept for inspection when something went wrong
    }
}
