// Description
//     benchmarkDamBreak: runs the paper's dam break (Lobovsky et al. 2014 geometry: a
//     0.6 x 0.3 m water column in a 1.61 x 0.6 m tank, l0 = 0.005 m, 120 x 60 = 7200 fluid
//     particles, one wall and two dummy layers) for a fixed physical time with the default
//     schemes and models (gravity shifting collision), built in code in a temporary case,
//     and prints wall time, steps, microseconds per fluid particle-step and the stage table.
//
// Usage
//     benchmarkDamBreak [endTime=0.1] [neighbourSearch=smallCellVerlet]

#include "TankCase.hpp"

#include "mps/FunctionObject.hpp"
#include "mps/MpsSolver.hpp"

#include <iostream>
#include <sstream>

int main(int argc, char* argv[])
{
    try {
        const std::string endTime = argc > 1 ? argv[1] : "0.1";
        const std::string search = argc > 2 ? argv[2] : "smallCellVerlet";
        mps::test::TankSpec spec;
        spec.l0 = 0.005;
        spec.tankColumns = 322;  // 1.61 m
        spec.tankRows = 120;     // 0.6 m
        spec.fluidColumns = 120;
        spec.fluidRows = 60;
        const auto root = std::filesystem::temp_directory_path() /
                          ("mps-benchmark-damBreak-" + std::to_string(::getpid()));
        mps::test::CaseFiles files(spec);
        files.text["system/controlDict"] += "endTime " + endTime + ";\nwriteInterval 1000;\n";
        files.text["system/mpsSchemes"] = "neighbourSearch " + search + ";\n";
        files.write(root, mps::test::makeTank(spec));

        std::ostringstream log;  // the per-step lines are not part of the measurement's output
        mps::FunctionObjectRegistry registry;
        mps::MpsSolver solver(mps::Case(root), registry, log);
        const mps::RunSummary summary = solver.run();
        std::cout << "dam break, 7200 fluid particles, l0 = 0.005 m, to t = " << endTime
                  << " s, neighbourSearch " << search << "\n"
                  << "wall time " << summary.wallTime << " s, " << summary.steps << " steps, "
                  << 1e6 * summary.wallTime / summary.fluidParticleSteps
                  << " us per fluid particle-step\n";
        solver.timers().print(std::cout, summary.fluidParticleSteps);
        std::filesystem::remove_all(root);
        return 0;
    } catch (const std::exception& error) {
        std::cerr << "benchmarkDamBreak: " << error.what() << "\n";
        return 1;
    }
}
