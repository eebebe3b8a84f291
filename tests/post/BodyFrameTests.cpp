// Samplers in a body's frame (`frame`) and the rigidBodyState output: bad input stops at the
// entry's line with what was expected; over time folders a framed sampler follows the
// body's particles.

#include "PostTestCase.hpp"
#include "core/CaseLattice.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "post/BodyFrame.hpp"
#include "post/PostFunctionObjects.hpp"

#include <Eigen/Geometry>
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

TEST_CASE("over time folders, framed locations follow the body's own particles", "[post][frame]")
{
    // The body's wall particles turned by a known rotation about a point and moved: the
    // locations go where that motion takes them; fluid and another shape's walls do not count.
    const int dimension = GENERATE(2, 3);
    CAPTURE(dimension);
    const Case simulationCase = caseWithModels("frameFollows" + std::to_string(dimension), "(gravity rigidBodies)");
    CaseLattice lattice = CaseLattice::read(simulationCase);
    lattice.dimension = dimension;
    lattice.shapes = {"column", "tank"};
    lattice.write(simulationCase);
    const post::BodyFrame frame(Dictionary::parse("type probes;\nframe tank;\n", "entry"), simulationCase);

    const Vector axis = dimension == 2 ? Vector::UnitZ() : Vector(1, 2, 3).normalized();
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.35, axis).toRotationMatrix();
    const Vector pivot(0.05, 0.02, 0);
    const Vector shift(0.013, -0.004, dimension == 2 ? 0 : 0.007);
    const auto move = [&](const Vector& x) -> Vector { return turn * (x - pivot) + pivot + shift; };
    ParticleFields particles;
    auto& reference = particles.add<Vector>("position0");
    auto& shape = particles.add<label>("shape");
    const auto add = [&](const Vector& x0, const Vector& x, ParticleType type, label shapeIndex) {
        particles.resize(particles.size() + 1);
        particles.position().back() = x;
        reference.back() = x0;
        particles.type().back() = static_cast<label>(type);
        shape.back() = shapeIndex;
    };
    for (int a = 0; a < 4; ++a) {
        for (int b = 0; b < 3; ++b) {
            for (int c = 0; c < (dimension == 2 ? 1 : 2); ++c) {
                const Vector x0(0.01 * a, 0.01 * b, 0.01 * c);
                add(x0, move(x0), b == 0 ? ParticleType::wall : ParticleType::dummy, 1);
            }
        }
    }
    add(Vector(0.2, 0.2, 0), Vector(0.3, 0.1, 0), ParticleType::fluid, 1);     // fluid of the shape
    add(Vector(0.4, 0.0, 0), Vector(0.4, 0.0, 0), ParticleType::wall, 0);      // the column's, at rest
    const numerics::ParticleState state{0.1, 1, 0.001, particles, nullptr};
    const std::vector<Vector> locations{Vector(0.05, 0.05, 0), Vector(-0.02, 0.1, dimension == 2 ? 0 : 0.03)};
    const std::vector<Vector> placed = frame.place(locations, state);
    REQUIRE(placed.size() == locations.size());
    for (std::size_t k = 0; k < locations.size(); ++k) {
        CHECK((placed[k] - move(locations[k])).norm() < 1e-14);
    }

    // A time folder without the reference positions: the error names the frame's line.
    ParticleFields bare(1);
    const numerics::ParticleState without{0.1, 1, 0.001, bare, nullptr};
    CHECK_THROWS_WITH(frame.place(locations, without),
                      Catch::Contains("entry:2") && Catch::Contains("'position0' and 'shape'"));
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
