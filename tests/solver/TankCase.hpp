#pragma once
// Test cases built in code: a rectangular tank (one wall layer and dummy layers around
// the bottom and both sides, and in 3D front and back, open at the top) with a block of
// fluid in its bottom-left corner (across the whole depth in 3D), written as a case directory the mpsSolve binary can run. Shared by the solver
// tests and the solver benchmark.

#include "core/CaseLattice.hpp"
#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/ParticleFields.hpp"
#include "core/TimeFolder.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace mps::test {

struct TankSpec {
    scalar l0 = 0.01;
    int tankColumns = 20;  // inner width in l0
    int tankRows = 30;     // wall height in l0
    int fluidColumns = 20;
    int fluidRows = 20;
    int wallLayers = 3;    // the first is `wall`, the others `dummy`
    int tankDepth = 0;     // inner depth in l0 along z, walls front and back, fluid across it;
                           // 0: a 2D tank
};

// Lobovsky's dam break at l0 = 0.02 m: a 0.6 x 0.3 m column in a 1.6 m tank.
inline TankSpec coarseDamBreak()
{
    TankSpec spec;
    spec.l0 = 0.02;
    spec.tankColumns = 80;
    spec.tankRows = 30;
    spec.fluidColumns = 30;
    spec.fluidRows = 15;
    return spec;
}

inline ParticleFields makeTank(const TankSpec& spec)
{
    const bool threeD = spec.tankDepth > 0;
    const int zFirst = threeD ? -spec.wallLayers : 0;
    const int zEnd = threeD ? spec.tankDepth + spec.wallLayers : 1;
    std::vector<Vector> x;
    std::vector<label> type;
    for (int c = zFirst; c < zEnd; ++c) {
        const int outsideZ = threeD ? std::max(c < 0 ? -c : 0, c >= spec.tankDepth ? c - spec.tankDepth + 1 : 0) : 0;
        for (int b = -spec.wallLayers; b < spec.tankRows; ++b) {
            for (int a = -spec.wallLayers; a < spec.tankColumns + spec.wallLayers; ++a) {
                const int outside = std::max({a < 0 ? -a : 0, a >= spec.tankColumns ? a - spec.tankColumns + 1 : 0,
                                              b < 0 ? -b : 0, outsideZ});
                const bool isFluid = outside == 0 && a < spec.fluidColumns && b < spec.fluidRows;
                if (outside == 0 && !isFluid) {
                    continue;
                }
                x.emplace_back((a + 0.5) * spec.l0, (b + 0.5) * spec.l0, threeD ? (c + 0.5) * spec.l0 : 0.0);
                type.push_back(outside == 0   ? static_cast<label>(ParticleType::fluid)
                               : outside == 1 ? static_cast<label>(ParticleType::wall)
                                              : static_cast<label>(ParticleType::dummy));
            }
        }
    }
    ParticleFields fields(x.size());
    fields.position() = x;
    fields.type() = type;
    auto& shape = fields.add<label>("shape", 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        shape[i] = type[i] == static_cast<label>(ParticleType::fluid) ? 1 : 0;
    }
    return fields;
}

// The walls of an empty tank (spec's fluid ignored) and after them fluid particles at the
// given positions and velocities, in that order.
inline ParticleFields emptyTankWith(TankSpec spec, const std::vector<Vector>& positions,
                                    const std::vector<Vector>& velocities)
{
    spec.fluidColumns = 0;
    spec.fluidRows = 0;
    const ParticleFields tank = makeTank(spec);
    ParticleFields fields(tank.size() + positions.size());
    for (std::size_t i = 0; i < tank.size(); ++i) {
        fields.position()[i] = tank.position()[i];
        fields.type()[i] = tank.type()[i];
    }
    fields.add<label>("shape", 0);
    for (std::size_t k = 0; k < positions.size(); ++k) {
        fields.position()[tank.size() + k] = positions[k];
        fields.U()[tank.size() + k] = velocities[k];
        fields.type()[tank.size() + k] = static_cast<label>(ParticleType::fluid);
    }
    return fields;
}

// The text of each case file, by path relative to the case; tests edit entries before writing.
struct CaseFiles {
    std::map<std::string, std::string> text;
    CaseLattice lattice;

    explicit CaseFiles(const TankSpec& spec)
    {
        lattice.l0 = spec.l0;
        lattice.dimension = spec.tankDepth > 0 ? 3 : 2;
        lattice.shapes = {"tank", "column"};
        const scalar zWall = spec.tankDepth > 0 ? spec.wallLayers * spec.l0 : 0;
        lattice.bounds = {{-spec.wallLayers * spec.l0, -spec.wallLayers * spec.l0, -zWall},
                          {(spec.tankColumns + spec.wallLayers) * spec.l0, spec.tankRows * spec.l0,
                           spec.tankDepth * spec.l0 + zWall}};
        text["constant/g"] = "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n";
        text["constant/physicalProperties"] = "rho 1000;\n";
        text["constant/mpsModels"] = "models (gravity shifting collision);\n";
        text["system/controlDict"] =
            "startFrom latestTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\ndeltaT 0.001;\n"
            "writeControl adjustableRunTime;\nwriteInterval 0.5;\nwriteFormat binary;\n"
            "writePrecision 10;\ntimeFormat general;\ntimePrecision 6;\nadjustTimeStep yes;\n"
            "maxCo 0.2;\nmaxDeltaT 0.001;\nfunctions { }\n";
        text["system/mpsSchemes"] = "neighbourSearch smallCellDirect;\n";
        text["system/mpsSolution"] =
            "pressure { solver BiCGSTAB; preconditioner diagonal; tolerance 1e-9; maxIter 2000; "
            "maxFailures 10; }\n";
    }

    void write(const std::filesystem::path& root, const ParticleFields& fields) const
    {
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "constant");
        std::filesystem::create_directories(root / "system");
        for (const auto& [path, body] : text) {
            const std::string object = std::filesystem::path(path).filename().string();
            Dictionary::parse(body, object).writeFile(root / path, "dictionary", object);
        }
        lattice.write(Case(root));
        writeTimeFolder(Case(root), "0", fields, Dictionary(), {WriteFormat::binary, 17});
    }
};

// A case folder of this process under the system's temporary folder, removed when the
// program ends unless MPS_KEEP_RUNS is set (to look at a failing run).
inline std::filesystem::path scratchCase(const std::string& name)
{
    struct Removal {
        std::vector<std::filesystem::path> roots;
        ~Removal()
        {
            if (std::getenv("MPS_KEEP_RUNS")) {
                return;
            }
            std::error_code ignored;
            for (const auto& root : roots) {
                std::filesystem::remove_all(root, ignored);
            }
        }
    };
    static Removal removal;
    auto root = std::filesystem::temp_directory_path() / ("mps-test-solver-" + std::to_string(::getpid()) + "-" + name);
    removal.roots.push_back(root);
    return root;
}

struct RunResult {
    int exitCode = -1;
    std::string log;

    // The end of the log, for a failing test's message.
    std::string tail(std::size_t characters = 3000) const
    {
        return log.substr(log.size() > characters ? log.size() - characters : 0);
    }
};

// Runs a built tool on the case and returns its exit code and combined output.
inline RunResult runTool(const std::string& tool, const std::filesystem::path& root)
{
    const auto logFile = root / ("log." + tool);
    const std::string command = std::string(MPS_BINARY_DIR) + "/" + tool + " -case " + root.string() +
                                " > " + logFile.string() + " 2>&1";
    const int status = std::system(command.c_str());
    RunResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(logFile);
    std::stringstream buffer;
    buffer << in.rdbuf();
    result.log = buffer.str();
    return result;
}

} // namespace mps::test
