#include "PostTestCase.hpp"
#include "core/FieldFile.hpp"
#include "core/TimeFolder.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "post/PostFunctionObjects.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>

using namespace mps;
using namespace mps::numerics;
using namespace mps::post;

namespace {

constexpr scalar l0 = 0.01;
const Vector boundsMin(-0.03, -0.03, 0);
const Vector boundsMax(0.43, 0.3, 0);

const std::string postFunctions = R"(
    probes
    {
        type probes; fields (p U); method weightedAverage;
        probeLocations ((0.2 0.03 0) (0.33 0.051 0) (0.2 0.25 0));
    }
    wall   { type probes; fields (p); method wallSensor; probeLocations ((0.405 0.015 0)); }
    gauges { type waveGauges; locations ((0.105 0 0) (0.3 0 0)); }
    front  { type surgeFront; }
)";

// Three states of a tank whose depth, pressure and velocity change with k.
ParticleFields state(int k)
{
    auto particles = test::hydrostaticTank(l0, 0.4, 0.06 + 0.02 * k);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        particles.p()[i] *= 1 + 0.1 * k;
        particles.U()[i] = Vector(0.1 * k * particles.position()[i].y(), -0.01 * k, 0);
    }
    return particles;
}

// The tools end their log with one line "End", as OpenFOAM's do.
std::size_t endLines(const std::string& log)
{
    std::size_t count = 0;
    for (std::size_t at = log.find("End\n"); at != std::string::npos; at = log.find("End\n", at + 1)) {
        count += at == 0 || log[at - 1] == '\n';
    }
    return count;
}

const std::vector<std::string> outputFiles{"probes/0.05/p", "probes/0.05/U", "wall/0.05/p",
                                           "gauges/0.05/height", "front/0.05/surgeFront"};

} // namespace

TEST_CASE("mpsProbes over time folders writes what the in-run function objects write", "[post][tools]")
{
    const auto root = test::freshFolder("postVersusInRun");
    const Case afterwards = test::writeCase(root / "afterwards", l0, boundsMin, boundsMax,
                                            postFunctions + "statistics { type solverStatistics; }");
    const Case inRun = test::writeCase(root / "inRun", l0, boundsMin, boundsMax, postFunctions);
    for (int k = 0; k < 3; ++k) {
        test::writeState(afterwards, 0.05 * (k + 1), state(k));
    }

    // In the run: the post types mpsSolve's main gives the solver, called after each step.
    const auto functions = Dictionary::parse("functions {" + postFunctions + "}", "controlDict");
    const std::string startTime = "0.05";
    auto objects = numerics::newFunctionObjects(functions.subDict("functions"), postFunctionObjects(), inRun,
                                                CaseLattice::read(inRun), startTime, 6);
    REQUIRE(objects.size() == 4);
    for (int k = 0; k < 3; ++k) {
        const auto particles = state(k);
        const numerics::ParticleState solverState{0.05 * (k + 1), k + 1, 0.05, particles};
        for (auto& object : objects) {
            object->execute(solverState);
        }
    }
    objects.clear();  // closes the files

    std::string log;
    REQUIRE(test::runTool("mpsProbes", "-case " + afterwards.root().string(), log) == 0);
    CHECK_THAT(log, Catch::Contains("Skipping statistics (type solverStatistics runs inside mpsSolve only)"));
    CHECK(endLines(log) == 1);
    for (const auto& file : outputFiles) {
        INFO(file);
        const auto expected = test::readLines(inRun.postProcessing() / file);
        REQUIRE(expected.size() > 3);
        CHECK(test::readLines(afterwards.postProcessing() / file) == expected);
    }
    // The gauges and the front follow the depth 0.06, 0.08, 0.10.
    const auto height = test::readLines(afterwards.postProcessing() / "gauges/0.05/height");
    CHECK(height.back() == "0.15          0.1           0.1          ");
}

TEST_CASE("mpsProbes -time and -latestTime sample only the selected folders", "[post][tools]")
{
    const auto root = test::freshFolder("probesSelection");
    const Case simulationCase = test::writeCase(root, l0, boundsMin, boundsMax, postFunctions);
    for (int k = 0; k < 3; ++k) {
        test::writeState(simulationCase, 0.05 * (k + 1), state(k));
    }
    std::string log;
    REQUIRE(test::runTool("mpsProbes", "-case " + root.string() + " -latestTime", log) == 0);
    const auto latest = test::readLines(root / "postProcessing/front/0.15/surgeFront");
    REQUIRE(latest.size() == 3);
    CHECK(latest[2].rfind("0.15 ", 0) == 0);
    REQUIRE(test::runTool("mpsProbes", "-case " + root.string() + " -time 0.1:", log) == 0);
    CHECK(test::readLines(root / "postProcessing/front/0.1/surgeFront").size() == 4);
}

TEST_CASE("mpsProbes reports bad dictionaries by file, keyword and expectation, with exit 1", "[post][tools]")
{
    const auto root = test::freshFolder("probesBad");
    const Case simulationCase = test::writeCase(root, l0, boundsMin, boundsMax, "");
    test::writeState(simulationCase, 0, state(0));
    const std::string data = MPS_TEST_DATA_DIR "/post/";

    struct BadCase {
        const char* file;
        std::vector<std::string> message;
    };
    const std::vector<BadCase> cases{
        {"badField.dict", {"badField.dict at line 7", "unknown field 'T'", "U p type"}},
        {"badMethod.dict", {"badMethod.dict at line 8", "method", "nearestParticle", "wallSensor"}},
        {"outsideDomain.dict", {"outsideDomain.dict at line 8", "probe 1 (2.5 0.05 0) is outside the domain"}},
        {"unknownType.dict", {"unknownType.dict at line 4", "unknown function object type 'waveGauge'",
                              "did you mean 'waveGauges'?"}},
    };
    for (const auto& bad : cases) {
        INFO(bad.file);
        std::string log;
        CHECK(test::runTool("mpsProbes", "-case " + root.string() + " -dict " + data + bad.file, log) == 1);
        CHECK_THAT(log, Catch::Contains("FATAL ERROR"));
        for (const auto& part : bad.message) {
            CHECK_THAT(log, Catch::Contains(part));
        }
    }
}

TEST_CASE("mpsFreeSurface marks the surface, writes its outline and the surge front", "[post][tools]")
{
    const auto root = test::freshFolder("freeSurface");
    const Case simulationCase = test::writeCase(root, l0, boundsMin, boundsMax, "");
    // A dam-break column 0.2 wide and 0.1 high against the left wall of the tank.
    ParticleFields column;
    test::addBlock(column, l0, 0, 0.2, 0, 0.1, ParticleType::fluid);
    test::addBlock(column, l0, -0.03, 0.43, -0.03, 0, ParticleType::wall);
    test::addBlock(column, l0, -0.03, 0, 0, 0.2, ParticleType::wall);
    test::addBlock(column, l0, 0.4, 0.43, 0, 0.2, ParticleType::wall);
    test::writeState(simulationCase, 0, column);

    std::string log;
    REQUIRE(test::runTool("mpsFreeSurface", "-case " + root.string(), log) == 0);
    CHECK(endLines(log) == 1);

    // The field of the default test (number density) is in the time folder, next to the
    // others and uniform/time.
    const auto particles = readTimeFolder(simulationCase, "0");
    REQUIRE(particles.has("freeSurface_numberDensity"));
    CHECK(readUniformTime(simulationCase, "0").get<scalar>("value") == 0);
    const auto& flags = particles.get<label>("freeSurface_numberDensity");
    std::size_t surface = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const Vector& x = particles.position()[i];
        const bool outer = x.y() > 0.1 - l0 || x.x() > 0.2 - l0;
        if (!particles.isFluid(i)) {
            CHECK(flags[i] == 0);
        } else if (outer) {
            CHECK(flags[i] == 1);  // the top row and the free side
        } else if (x.y() < 0.1 - 2 * l0 && x.x() < 0.2 - 2 * l0) {
            CHECK(flags[i] == 0);  // well inside
        }
        surface += flags[i];
    }

    // One ordered chain through every surface particle, each step to a close neighbour.
    const auto csv = test::readLines(root / "postProcessing/freeSurface/0/outline.csv");
    REQUIRE(csv.size() == surface + 1);
    CHECK(csv[0] == "chain,x,y,z");
    std::vector<Vector> chain;
    for (std::size_t k = 1; k < csv.size(); ++k) {
        CHECK(csv[k].rfind("0,", 0) == 0);
        Vector point = Vector::Zero();
        std::sscanf(csv[k].c_str(), "0,%lf,%lf,%lf", &point.x(), &point.y(), &point.z());
        chain.push_back(point);
    }
    for (std::size_t k = 1; k < chain.size(); ++k) {
        CHECK((chain[k] - chain[k - 1]).norm() < 2.1 * l0);
    }
    const auto vtp = test::readText(root / "postProcessing/freeSurface/0/outline.vtp");
    CHECK_THAT(vtp, Catch::Contains("NumberOfVerts=\"0\" NumberOfLines=\"1\""));
    CHECK_THAT(vtp, Catch::Contains("<VTKFile type=\"PolyData\""));

    CHECK_THAT(test::readText(root / "postProcessing/freeSurface/outline.vtp.series"),
               Catch::Contains("{ \"name\" : \"0/outline.vtp\", \"time\" : 0 }"));

    const auto front = test::readLines(root / "postProcessing/freeSurface/0/surgeFront");
    REQUIRE(front.size() == 3);
    CHECK(front[1] == "# Time        front         height       ");
    CHECK(front[2] == "0             0.2           0.1          ");

    CHECK(test::runTool("mpsFreeSurface", "-case " + root.string() + " -method nearest", log) == 1);
    CHECK_THAT(log, Catch::Contains("option -method: unknown free-surface scheme 'nearest'; valid names: coveredCircle numberDensity"));
}


TEST_CASE("mpsFreeSurface in 3D marks the outer layer of a cube and writes its surface points", "[post][tools][3D]")
{
    const auto root = test::freshFolder("freeSurface3D");
    const scalar side = 0.1;
    const Case simulationCase =
        test::writeCase(root, l0, Vector(-0.03, -0.03, -0.03), Vector(0.13, 0.13, 0.13), "", 3);
    // A cube of water standing on a wall slab three layers deep.
    ParticleFields cube;
    const auto cells = std::lround(side / l0);
    for (long i = 0; i < cells; ++i) {
        for (long k = 0; k < cells; ++k) {
            const scalar x = (i + 0.5) * l0;
            const scalar z = (k + 0.5) * l0;
            for (long j = 0; j < cells; ++j) {
                test::addParticle(cube, Vector(x, (j + 0.5) * l0, z), ParticleType::fluid);
            }
            for (long layer = 1; layer <= 3; ++layer) {
                test::addParticle(cube, Vector(x, (0.5 - layer) * l0, z),
                                  layer == 1 ? ParticleType::wall : ParticleType::dummy);
            }
        }
    }
    test::writeState(simulationCase, 0, cube);

    std::string log;
    REQUIRE(test::runTool("mpsFreeSurface", "-case " + root.string() + " -method coveredCircle", log) == 0);
    CHECK_THAT(log, !Catch::Contains("outline chains"));  // a 3D surface is not a chain

    // The covered sphere flags the top layer and the four free sides, and nothing deeper
    // than one layer in.
    const auto particles = readTimeFolder(simulationCase, "0");
    const auto& flags = particles.get<label>("freeSurface_coveredCircle");
    std::size_t surface = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const Vector& x = particles.position()[i];
        const auto nearFace = [&](scalar depth) {
            return x.y() > side - depth || x.x() < depth || x.x() > side - depth || x.z() < depth ||
                   x.z() > side - depth;
        };
        if (!particles.isFluid(i)) {
            CHECK(flags[i] == 0);
        } else if (nearFace(l0)) {
            CHECK(flags[i] == 1);
        } else if (!nearFace(2 * l0)) {
            CHECK(flags[i] == 0);
        }
        surface += flags[i];
    }

    // Every surface particle is a point of its own in the outline, as a VTK vertex.
    const auto csv = test::readLines(root / "postProcessing/freeSurface/0/outline.csv");
    CHECK(csv.size() == surface + 1);
    const auto vtp = test::readText(root / "postProcessing/freeSurface/0/outline.vtp");
    CHECK_THAT(vtp, Catch::Contains("NumberOfVerts=\"" + std::to_string(surface) + "\" NumberOfLines=\"0\""));

    // The front is the cube's far face, the height its top.
    const auto front = test::readLines(root / "postProcessing/freeSurface/0/surgeFront");
    REQUIRE(front.size() == 3);
    CHECK(front[2] == "0             0.1           0.1          ");
}
