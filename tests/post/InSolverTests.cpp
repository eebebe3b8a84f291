#include "PostTestCase.hpp"
#include "core/CaseLattice.hpp"
#include "core/TimeFolder.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/solver/MpsSolver.hpp"
#include "post/PostFunctionObjects.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <sstream>

using namespace mps;
using namespace mps::numerics;
using namespace mps::post;

namespace {

constexpr scalar l0 = 0.01;

// The same samplers under two names: one set runs inside the solver, the other afterwards.
std::string samplers(const std::string& suffix)
{
    return "probes" + suffix + " { type probes; fields (p U); probeLocations ((0.05 0.03 0) (0.0737 0.052 0)); }\n" +
           "wall" + suffix + " { type probes; fields (p); method wallSensor; probeLocations ((0.105 0.015 0)); }\n" +
           "gauges" + suffix + " { type waveGauges; locations ((0.05 0 0)); }\n" +
           "front" + suffix + " { type surgeFront; }\n";
}

// Still water 0.08 deep in a tank 0.1 wide, one wall layer and two dummy layers.
Case writeStillTank(const std::filesystem::path& root)
{
    ParticleFields particles;
    test::addBlock(particles, l0, 0, 0.1, 0, 0.08, ParticleType::fluid);
    test::addBlock(particles, l0, -0.01, 0.11, -0.01, 0, ParticleType::wall);
    test::addBlock(particles, l0, -0.03, 0.13, -0.03, -0.01, ParticleType::dummy);
    test::addBlock(particles, l0, -0.01, 0, 0, 0.15, ParticleType::wall);
    test::addBlock(particles, l0, -0.03, -0.01, 0, 0.15, ParticleType::dummy);
    test::addBlock(particles, l0, 0.1, 0.11, 0, 0.15, ParticleType::wall);
    test::addBlock(particles, l0, 0.11, 0.13, 0, 0.15, ParticleType::dummy);

    std::filesystem::create_directories(root / "system");
    std::filesystem::create_directories(root / "constant");
    const std::map<std::string, std::string> files{
        {"constant/g", "dimensions [0 1 -2 0 0 0 0]; value (0 -9.81 0);"},
        {"constant/physicalProperties", "rho 1000;"},
        {"constant/mpsModels", "models (gravity);"},
        {"system/mpsSchemes", "neighbourSearch cellLinked;"},
        {"system/mpsSolution", "pressure { solver BiCGSTAB; preconditioner diagonal; tolerance 1e-9; maxIter 2000; maxFailures 10; }"},
        {"system/controlDict",
         "startFrom latestTime; startTime 0; stopAt endTime; endTime 0.1; deltaT 0.001;\n"
         "writeControl adjustableRunTime; writeInterval 0.05; writeFormat binary; writePrecision 6;\n"
         "timeFormat general; timePrecision 6; adjustTimeStep yes; maxCo 0.2; maxDeltaT 0.001;\n"
         "functions {\n" + samplers("") + "}\n"},
    };
    for (const auto& [path, text] : files) {
        std::ofstream(root / path) << "FoamFile { version 2.0; format ascii; class dictionary; }\n" << text << "\n";
    }
    const Case simulationCase(root);
    CaseLattice lattice;
    lattice.l0 = l0;
    lattice.shapes = {"tank", "water"};
    lattice.bounds = {{-0.03, -0.03, 0}, {0.13, 0.15, 0}};
    lattice.write(simulationCase);
    writeTimeFolder(simulationCase, "0", particles, Dictionary(), {WriteFormat::binary, 17});
    return simulationCase;
}

// Data rows of a sample file by their time column.
std::map<std::string, std::string> rowsByTime(const std::filesystem::path& file)
{
    std::map<std::string, std::string> rows;
    for (const auto& line : test::readLines(file)) {
        if (!line.empty() && line[0] != '#') {
            rows[line.substr(0, line.find(' '))] = line;
        }
    }
    return rows;
}

} // namespace

TEST_CASE("Inside mpsSolve the samplers write every step, and equal mpsProbes at write times", "[post][solver]")
{
    const auto root = test::freshFolder("inSolver");
    const Case simulationCase = writeStillTank(root);
    {
        const FunctionObjectTypes types("function object type", solverFunctionObjects(), postFunctionObjects());
        std::ostringstream log;
        MpsSolver solver(simulationCase, types, log);
        solver.run();
    }
    std::ofstream(root / "system/postDict") << "functions {\n" << samplers("Post") << "}\n";
    std::string log;
    REQUIRE(test::runTool("mpsProbes", "-case " + root.string() + " -dict system/postDict -noZero", log) == 0);

    const std::vector<std::pair<std::string, std::string>> pairs{
        {"probes/0/p", "probesPost/0.05/p"}, {"probes/0/U", "probesPost/0.05/U"},
        {"wall/0/p", "wallPost/0.05/p"}, {"gauges/0/height", "gaugesPost/0.05/height"},
        {"front/0/surgeFront", "frontPost/0.05/surgeFront"}};
    for (const auto& [inRun, afterwards] : pairs) {
        INFO(inRun << " and " << afterwards);
        const auto during = rowsByTime(simulationCase.postProcessing() / inRun);
        const auto after = rowsByTime(simulationCase.postProcessing() / afterwards);
        CHECK(during.size() >= 100);  // every step, at most 1 ms apart, to t = 0.1
        REQUIRE(after.size() == 2);  // the written times 0.05 and 0.1
        for (const auto& [time, row] : after) {
            REQUIRE(during.count(time) == 1);
            CHECK(during.at(time) == row);
        }
    }
    // Still water: the gauge reads the depth, the wall sensor about rho g (H - y).
    const auto gauge = rowsByTime(simulationCase.postProcessing() / "gaugesPost/0.05/height");
    CHECK(std::stod(gauge.at("0.1").substr(14)) == Approx(0.08).margin(l0 / 2));
    // The start from rest has settled by 0.1 s: within 5 % of rho g H.
    const auto wall = rowsByTime(simulationCase.postProcessing() / "wallPost/0.05/p");
    const scalar rhoGH = 1000 * 9.81 * 0.08;
    CHECK(std::stod(wall.at("0.1").substr(14)) == Approx(1000 * 9.81 * (0.08 - 0.015)).margin(0.05 * rhoGH));
}
