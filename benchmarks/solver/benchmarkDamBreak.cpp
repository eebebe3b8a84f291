// Description
//     benchmarkDamBreak: runs the paper's dam break (Lobovsky et al. 2014 geometry: a
//     0.6 x 0.3 m water column in a 1.61 x 0.6 m tank, l0 = 0.005 m, 120 x 60 = 7200 fluid
//     particles, one wall and two dummy layers) for a fixed physical time, built in code in
//     a temporary case, once per setting: the default method with the models gravity,
//     shifting and collision and the tutorials' pressure tolerance 1e-6, then the settings
//     the study weighs and the paper's set. For each it prints the stage table,
//     and at the end one line per setting: steps, processor and wall time, microseconds per
//     fluid particle-step and the ratio of its processor time to the default's, all from the
//     same run of the program, so that the ratios hold on a shared machine.
//
// Usage
//     benchmarkDamBreak [endTime=0.1] [neighbourSearch=smallCellVerlet] [setting ...]
//     settings: default defaultDiagonal defaultBiCGSTAB defaultCHOLMOD tolerance1e-8 coveredCircleSurface
//               neumannLayersWalls paper (default all)

#include "TankCase.hpp"

#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/solver/MpsSolver.hpp"

#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace {

struct Setting {
    const char* name;
    const char* what;
    const char* schemes;   // appended to system/mpsSchemes
    const char* models;    // appended to constant/mpsModels
    const char* control;   // appended to system/controlDict
    const char* tolerance; // of the pressure solve
    const char* solver = "";  // the solver's default: PCG (twoLevel), BiCGSTAB for Neumann walls
};

const Setting settings[] = {
    {"default", "the default method (the solver's defaults: two-level conjugate gradients)", "", "", "", "1e-6"},
    {"defaultDiagonal", "the default method, diagonally preconditioned conjugate gradients", "", "", "", "1e-6",
     "solver PCG; preconditioner diagonal;"},
    {"defaultBiCGSTAB", "the default method, BiCGSTAB", "", "", "", "1e-6", "solver BiCGSTAB; preconditioner diagonal;"},
    {"defaultCHOLMOD", "the default method, direct Cholesky (CHOLMOD)", "", "", "", "1e-6", "solver CHOLMOD;"},
    {"tolerance1e-8", "pressure tolerance 1e-8 instead of 1e-6", "", "", "", "1e-8"},
    {"coveredCircleSurface", "freeSurface coveredCircle instead of numberDensity", "freeSurface coveredCircle;\n",
     "", "", "1e-6"},
    {"neumannLayersWalls", "wallBoundary neumannLayers instead of dummyParticles (so BiCGSTAB)",
     "wallBoundary neumannLayers;\n", "", "", "1e-6"},
    {"paper", "etc/caseDicts/paper, BiCGSTAB", "#includeEtc \"caseDicts/paper/mpsSchemes\"\n",
     "#includeEtc \"caseDicts/paper/mpsModels\"\n", "#includeEtc \"caseDicts/paper/controlDict\"\n", "1e-6"},
};

struct Measured {
    const Setting* setting;
    mps::numerics::RunSummary summary;
    double cpuSeconds;
    double solveSeconds;
};

Measured run(const Setting& setting, const std::string& endTime, const std::string& search)
{
    mps::test::TankSpec spec;
    spec.l0 = 0.005;
    spec.tankColumns = 322;  // 1.61 m
    spec.tankRows = 120;     // 0.6 m
    spec.fluidColumns = 120;
    spec.fluidRows = 60;
    const auto root = std::filesystem::temp_directory_path() /
                      ("mps-benchmark-damBreak-" + std::to_string(::getpid()) + "-" + setting.name);
    mps::test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime " + endTime + ";\nwriteInterval 1000;\n" + setting.control;
    files.text["system/mpsSchemes"] = "neighbourSearch " + search + ";\n" + setting.schemes;
    files.text["constant/mpsModels"] += setting.models;
    files.text["system/mpsSolution"] =
        "pressure { " + std::string(setting.solver) + " tolerance " + setting.tolerance + "; maxIter 2000; }\n";
    files.write(root, mps::test::makeTank(spec));

    std::ostringstream log;  // the per-step lines are not part of the measurement's output
    mps::numerics::MpsSolver solver(mps::Case(root), mps::numerics::solverFunctionObjects(), log);
    const std::clock_t start = std::clock();
    const mps::numerics::RunSummary summary = solver.run();
    const double cpu = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    std::cout << "\n== " << setting.name << ": " << setting.what << "\n"
              << "wall time " << summary.wallTime << " s, processor time " << cpu << " s, "
              << summary.steps << " steps, "
              << 1e6 * summary.wallTime / summary.fluidParticleSteps << " us per fluid particle-step\n";
    solver.timers().print(std::cout, summary.fluidParticleSteps);
    std::filesystem::remove_all(root);
    return {&setting, summary, cpu, solver.timers().seconds(mps::numerics::TimedStage::solve)};
}

constexpr const char* usage =
    "Usage: benchmarkDamBreak [endTime=0.1] [neighbourSearch=smallCellVerlet] [setting ...]\n";

} // namespace

int main(int argc, char* argv[])
{
    try {
        const std::string endTime = argc > 1 ? argv[1] : "0.1";
        if (endTime == "-h" || endTime == "-help" || endTime == "--help") {
            std::cout << usage << "settings:";
            for (const auto& s : settings) {
                std::cout << ' ' << s.name;
            }
            std::cout << " (default all)\n";
            return 0;
        }
        char* end = nullptr;
        if (std::strtod(endTime.c_str(), &end) <= 0 || *end != '\0') {
            throw std::runtime_error("endTime must be a positive number, not '" + endTime + "'\n" + usage);
        }
        const std::string search = argc > 2 ? argv[2] : "smallCellVerlet";
        std::vector<const Setting*> chosen;
        for (int a = 3; a < argc; ++a) {
            const Setting* found = nullptr;
            for (const auto& s : settings) {
                found = std::string(argv[a]) == s.name ? &s : found;
            }
            if (!found) {
                std::string valid;
                for (const auto& s : settings) {
                    valid += std::string(" ") + s.name;
                }
                throw std::runtime_error("unknown setting '" + std::string(argv[a]) + "'; valid:" + valid);
            }
            chosen.push_back(found);
        }
        if (chosen.empty()) {
            for (const auto& s : settings) {
                chosen.push_back(&s);
            }
        }
        std::cout << "dam break, 7200 fluid particles, l0 = 0.005 m, to t = " << endTime
                  << " s, neighbourSearch " << search << ", one run per setting\n";
        std::vector<Measured> results;
        for (const Setting* s : chosen) {
            results.push_back(run(*s, endTime, search));
        }
        const double reference = results.front().cpuSeconds;
        std::cout << "\nsetting                 steps  cpu (s)  wall (s)  us/particle-step (cpu)  solve (s)  cpu / "
                  << results.front().setting->name << "\n";
        for (const auto& r : results) {
            std::cout << std::left << std::setw(22) << r.setting->name << std::right << std::setw(7)
                      << r.summary.steps << std::fixed << std::setprecision(2) << std::setw(9)
                      << r.cpuSeconds << std::setw(10) << r.summary.wallTime << std::setw(24)
                      << 1e6 * r.cpuSeconds / r.summary.fluidParticleSteps << std::setw(11)
                      << r.solveSeconds << std::setw(12) << std::setprecision(3)
                      << r.cpuSeconds / reference << "\n"
                      << std::defaultfloat;
        }
        return 0;
    } catch (const std::exception& error) {
        std::cerr << "benchmarkDamBreak: " << error.what() << "\n";
        return 1;
    }
}
