// Particles leaving the domain: through a face the case declares open (the sky above an
// open tank) they are outflow, by design; through any other face they are lost, with a
// warning, and count towards the runaway limit.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

using namespace mps;

TEST_CASE("a particle leaving through an open face is outflow, one leaving through a closed face is lost",
          "[solver][outflow]")
{
    // An empty tank 0.1 m wide, walls to x = 0.13 m, no forces. One particle rises at
    // 5 m/s out of the open top (domain yMax 0.1 m, open), one moves at 5 m/s out of the
    // right side beyond the wall (xMax 0.16 m, closed), one stays at rest.
    test::TankSpec spec;
    spec.tankColumns = 10;
    spec.tankRows = 6;
    spec.fluidColumns = 0;
    spec.fluidRows = 0;
    const ParticleFields tank = test::makeTank(spec);
    ParticleFields fields(tank.size() + 3);
    for (std::size_t i = 0; i < tank.size(); ++i) {
        fields.position()[i] = tank.position()[i];
        fields.type()[i] = tank.type()[i];
    }
    fields.add<label>("shape", 0);
    const std::size_t rising = tank.size(), leaving = rising + 1, resting = rising + 2;
    fields.position()[rising] = Vector(0.05, 0.04, 0);
    fields.U()[rising] = Vector(0, 5, 0);
    fields.position()[leaving] = Vector(0.145, 0.04, 0);
    fields.U()[leaving] = Vector(5, 0, 0);
    fields.position()[resting] = Vector(0.05, 0.005, 0);
    for (const std::size_t i : {rising, leaving, resting}) {
        fields.type()[i] = static_cast<label>(ParticleType::fluid);
    }

    test::CaseFiles files(spec);
    files.text["constant/mpsModels"] = "models ();\n";
    files.text["system/controlDict"] += "endTime 0.02;\nwriteInterval 0.02;\n"
                                        "functions { statistics { type solverStatistics; interval 1; } }\n";
    files.text["system/mpsSchemes"] += "domain { min (-0.05 -0.05 0); max (0.16 0.1 0); open (yMax); }\n";
    files.text["system/mpsSolution"] += "runaway { maxLostFraction 0.9; }\n";
    const auto root = test::scratchCase("outflow");
    files.write(root, fields);
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);
    CHECK_THAT(run.log, Catch::Contains("Particles removed (left the domain): 2, of which 1 through its open faces"));
    CHECK_THAT(run.log, Catch::Contains("1 particle(s) left through the open faces of the domain"));
    // Only the lost one is warned about, at the step it left.
    CHECK_THAT(run.log, Catch::Contains("left the domain and is removed"));
    CHECK(run.log.find("WARNING") == run.log.rfind("WARNING"));

    const Dictionary uniform = Dictionary::readFile(root / "0.02" / "uniform" / "time");
    CHECK(uniform.get<label>("removedParticles") == 2);
    CHECK(uniform.get<label>("outflowParticles") == 1);
}

TEST_CASE("an unknown face of the domain is named with the valid ones", "[solver][outflow][bad]")
{
    test::TankSpec spec;
    spec.tankColumns = 6;
    spec.tankRows = 6;
    spec.fluidColumns = 4;
    spec.fluidRows = 4;
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.002;\n";
    files.text["system/mpsSchemes"] += "domain { min (-0.1 -0.1 0); max (0.2 0.2 0); open (top); }\n";
    const auto root = test::scratchCase("outflowBadFace");
    files.write(root, test::makeTank(spec));
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.log);
    CHECK(run.exitCode == 1);
    CHECK_THAT(run.log, Catch::Contains("unknown face 'top'; expected any of xMin xMax yMin yMax zMin zMax"));
    CHECK_THAT(run.log, Catch::Contains("mpsSchemes"));
}
