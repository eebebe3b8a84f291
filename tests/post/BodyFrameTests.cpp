// Samplers in a body's frame (`frame`) and the rigidBodyState output: bad input stops at the
// entry's line with what was expected; a framed sampler over time folders is refused.

#include "PostTestCase.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "post/BodyFrame.hpp"
#include "post/PostFunctionObjects.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace mps;

namespace {

// A case whose constant/mpsModels has `models` and a rigidBodies body `tank`.
Case caseWithModels(const std::string& name, const std::string& models)
{
    const auto root = test::freshFolder(name);
    const Case simulationCase = test::writeCase(root, 0.01, Vector(-0.03, -0.03, 0), Vector(0.13, 0.15, 0), "");
    std::ofstream(root / "constant" / "mpsModels")
        << "FoamFile { version 2.0; format ascii; class dictionary; object mpsModels; }\n"
        << "models " << models << ";\n"
        << "rigidBodiesCoeffs { tank { shapes (tank); motion sinusoidal; amplitude (0.01 0 0); omega 1; } }\n";
    return simulationCase;
}

test::FunctionObjectInputs inputs(const Case& simulationCase, const std::string& text)
{
    return {"entry", Dictionary::parse(text, "controlDict.functions.entry"), simulationCase,
            CaseLattice::read(simulationCase), "0"};
}

} // namespace

TEST_CASE("a frame names a body of the rigidBodies model, at its line", "[post][frame][errors]")
{
    const Case listed = caseWithModels("frameListed", "(gravity rigidBodies)");
    const Case unlisted = caseWithModels("frameUnlisted", "(gravity)");
    const Dictionary good = Dictionary::parse("type waveGauges;\nframe tank;\n", "entry");
    CHECK(post::BodyFrame(good, listed).moves());
    CHECK_FALSE(post::BodyFrame(Dictionary::parse("type waveGauges;\n", "entry"), listed).moves());
    CHECK_THROWS_WITH(post::BodyFrame(Dictionary::parse("type waveGauges;\nframe box;\n", "entry"), listed),
                      Catch::Contains("entry:2") && Catch::Contains("no body 'box' of the rigidBodies model"));
    CHECK_THROWS_WITH(post::BodyFrame(good, unlisted), Catch::Contains("no body 'tank' of the rigidBodies model"));
}

TEST_CASE("a framed sampler over written time folders is an error at its frame line", "[post][frame][errors]")
{
    const Case simulationCase = caseWithModels("frameOverTimes", "(gravity rigidBodies)");
    const post::BodyFrame frame(Dictionary::parse("type probes;\nframe tank;\n", "entry"), simulationCase);
    const ParticleFields particles(1);
    const numerics::ParticleState state{0.1, 1, 0.001, particles, nullptr};
    CHECK_THROWS_WITH(frame.place({Vector(0.05, 0.05, 0)}, state),
                      Catch::Contains("entry:2") && Catch::Contains("inside mpsSolve only"));
}

TEST_CASE("a probe's face does not move with a body", "[post][frame][errors]")
{
    const Case simulationCase = caseWithModels("frameFace", "(gravity rigidBodies)");
    const numerics::FunctionObjectTypes& types = post::postFunctionObjects();
    const auto entry = inputs(simulationCase, "type probes;\nfields (p);\nprobeLocations ((0 0.05 0));\n"
                                              "method wallSensor;\nface { diameter 0.004; normal (1 0 0); }\n"
                                              "frame tank;\n");
    CHECK_THROWS_WITH(types.select(entry.dict, "type")(entry),
                      Catch::Contains("a sensor face does not move with a body"));
}

TEST_CASE("rigidBodyState needs the rigidBodies model, at its type line", "[post][frame][errors]")
{
    const numerics::FunctionObjectTypes& types = numerics::solverFunctionObjects();
    const Case unlisted = caseWithModels("stateUnlisted", "(gravity)");
    const auto bad = inputs(unlisted, "type rigidBodyState;\n");
    CHECK_THROWS_WITH(types.select(bad.dict, "type")(bad),
                      Catch::Contains("entry:1") && Catch::Contains("which constant/mpsModels does not list"));
    // With the model: one file per body, named by it.
    const Case listed = caseWithModels("stateListed", "(gravity rigidBodies)");
    const auto good = inputs(listed, "type rigidBodyState;\n");
    CHECK_NOTHROW(types.select(good.dict, "type")(good));
    CHECK(std::filesystem::exists(listed.postProcessing() / "entry" / "0" / "tank.dat"));
}
