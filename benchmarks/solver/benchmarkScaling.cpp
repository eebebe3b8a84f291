// Description
//     benchmarkScaling: how the cost of a step grows with the particle count. The paper's
//     dam break (a 0.6 x 0.3 m column in a 1.61 x 0.6 m tank, one wall and two dummy layers)
//     at 10^4 fluid particles and up by factors of about 3 (with -dimension 3: across the
//     experiment's 0.15 m width at l0 = 0.02, 0.01, 0.005 m, ...), each run for the same number of
//     fixed steps from rest with the solver's defaults (or the schemes and pressure solver
//     given), one run per size in one process.
//     Per size: all particles, microseconds per particle-step (all particles, wall time),
//     its ratio to the smallest size's (1 for a linear cost), the mean pressure iterations
//     per step and bytes per particle (the growth of the process's peak resident memory
//     over its start, divided by all particles; the sizes run smallest first, so each peak
//     is that size's).
//
// Usage
//     benchmarkScaling [-maxParticles 1000000] [-steps 10] [-dimension 2|3] [-schemes ENTRIES] [-pressure ENTRIES]
//     benchmarkScaling -dimension 3 -maxParticles 216000      (3D at l0 = 0.02, 0.01 and 0.005 m)
//     benchmarkScaling -schemes "wallBoundary dummyParticles;" -pressure "solver PCG; preconditioner BoomerAMG;"
//         ENTRIES: system/mpsSchemes entries, and entries of system/mpsSolution's pressure
//     OMP_NUM_THREADS=1 benchmarkScaling ...     (every core by default, as mpsSolve)

#include "TankCase.hpp"

#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/solver/MpsSolver.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The process's peak resident memory (VmHWM), in bytes.
double peakResidentBytes()
{
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("VmHWM:", 0) == 0) {
            return 1024.0 * std::stod(line.substr(6));  // the value is in kB
        }
    }
    throw std::runtime_error("no VmHWM in /proc/self/status");
}

// The mean of the "p: N iterations" of the per-step log lines.
double meanIterations(const std::string& log)
{
    static const std::regex pattern("p: ([0-9]+) iterations");
    double sum = 0;
    int count = 0;
    for (std::sregex_iterator it(log.begin(), log.end(), pattern), end; it != end; ++it) {
        sum += std::stod((*it)[1].str());
        ++count;
    }
    return count > 0 ? sum / count : 0;
}

struct Size {
    mps::test::TankSpec spec;
    std::size_t particles = 0;
};

// The dam break with `rows` fluid rows (H = 0.3 m over rows l0) and 2 rows columns; in
// 3D across Lobovsky's 0.15 m wide tank, rows / 2 deep.
Size damBreak(int rows, int dimension)
{
    Size size;
    size.spec.l0 = 0.3 / rows;
    size.spec.fluidRows = rows;
    size.spec.fluidColumns = 2 * rows;
    size.spec.tankRows = 2 * rows;
    size.spec.tankColumns = static_cast<int>(std::lround(1.61 / size.spec.l0));
    size.spec.tankDepth = dimension == 3 ? rows / 2 : 0;
    return size;
}

// The sizes: in 2D about 10^4 fluid particles and up by factors of about 3; in 3D l0 = 0.02,
// 0.01, 0.005 m, ... (3150, 27 000, 216 000 fluid particles: 7, 15, 30 across), about 8
// times the last.
std::vector<int> sizeRows(int dimension, long maxFluidParticles)
{
    std::vector<int> rows;
    if (dimension == 3) {
        for (int r = 15; static_cast<double>(r) * r * r <= maxFluidParticles * 1.0001; r *= 2) {  // r x 2r x r/2
            rows.push_back(r);
        }
        return rows;
    }
    for (double fluid = 1e4; fluid <= maxFluidParticles * 1.0001; fluid *= std::sqrt(10.0)) {
        rows.push_back(std::max(4, static_cast<int>(std::lround(std::sqrt(fluid / 2)))));
    }
    return rows;
}

// The value after option argv[a]; a is moved onto it.
std::string optionValue(int& a, int argc, char* argv[])
{
    if (a + 1 >= argc) {
        throw std::runtime_error(std::string("option ") + argv[a] + " needs a value");
    }
    return argv[++a];
}

long positiveOption(int& a, int argc, char* argv[])
{
    const std::string option = argv[a];
    const std::string text = optionValue(a, argc, argv);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (!(value >= 1) || *end != '\0') {
        throw std::runtime_error("option " + option + ": expected a positive whole number, not '" + text + "'");
    }
    return static_cast<long>(value);
}

} // namespace

int main(int argc, char* argv[])
{
    try {
        long maxParticles = 1000000;
        long steps = 10;
        int dimension = 2;
        std::string schemes;
        std::string pressure;
        for (int a = 1; a < argc; ++a) {
            const std::string option = argv[a];
            if (option == "-maxParticles") {
                maxParticles = positiveOption(a, argc, argv);
            } else if (option == "-steps") {
                steps = positiveOption(a, argc, argv);
            } else if (option == "-dimension") {
                const std::string value = optionValue(a, argc, argv);
                if (value != "2" && value != "3") {
                    throw std::runtime_error("option -dimension: expected 2 or 3, not '" + value + "'");
                }
                dimension = std::stoi(value);
            } else if (option == "-schemes") {
                schemes = optionValue(a, argc, argv);
            } else if (option == "-pressure") {
                pressure = optionValue(a, argc, argv);
            } else if (option == "-h" || option == "-help" || option == "--help") {
                std::cout << "Usage: benchmarkScaling [-maxParticles 1000000] [-steps 10] [-dimension 2|3] "
                             "[-schemes ENTRIES] [-pressure ENTRIES]\n";
                return 0;
            } else {
                throw std::runtime_error("unknown option '" + option + "'; valid: -maxParticles N, -steps N, "
                                         "-dimension 2|3, -schemes ENTRIES, -pressure ENTRIES");
            }
        }
        const double baseline = peakResidentBytes();
        std::cout << dimension << "D dam break from rest, " << steps << " fixed steps per size, the solver's defaults"
                  << (schemes.empty() ? "" : ", mpsSchemes { " + schemes + " }")
                  << (pressure.empty() ? "" : ", pressure { " + pressure + " }") << "\n\n"
                  << "fluid particles  all particles        l0  us/particle-step  / smallest  "
                     "iterations  bytes/particle\n";
        double smallest = 0;
        for (const int rows : sizeRows(dimension, maxParticles)) {
            Size size = damBreak(rows, dimension);
            const mps::ParticleFields fields = mps::test::makeTank(size.spec);
            size.particles = fields.size();
            // A fixed step of a tenth of l0 over the column's fall speed: the same Courant
            // number at every size.
            const double deltaT = 0.1 * size.spec.l0 / std::sqrt(2 * 9.81 * 0.3);
            mps::test::CaseFiles files(size.spec);
            std::ostringstream control;
            control << std::setprecision(17) << "adjustTimeStep no;\ndeltaT " << deltaT << ";\nendTime "
                    << deltaT * (static_cast<double>(steps) + 0.5) << ";\nwriteInterval 1e9;\n";
            files.text["system/controlDict"] += control.str();
            files.text["system/mpsSchemes"] = schemes + "\n";
            files.text["system/mpsSolution"] = "pressure { tolerance 1e-8; maxIter 5000; " + pressure + " }\n";
            const auto root = std::filesystem::temp_directory_path() /
                              ("mps-benchmark-scaling-" + std::to_string(::getpid()));
            files.write(root, fields);
            std::ostringstream log;
            mps::numerics::RunSummary summary;
            {
                mps::numerics::MpsSolver solver(mps::Case(root), mps::numerics::solverFunctionObjects(), log);
                summary = solver.run();
            }
            std::filesystem::remove_all(root);
            const double perParticleStep =
                1e6 * summary.wallTime / (static_cast<double>(size.particles) * static_cast<double>(summary.steps));
            smallest = smallest > 0 ? smallest : perParticleStep;
            const long fluidParticles = static_cast<long>(size.spec.fluidRows) * size.spec.fluidColumns *
                                        std::max(1, size.spec.tankDepth);
            std::cout << std::setw(15) << fluidParticles << std::setw(15)
                      << size.particles << std::setw(10) << std::setprecision(3) << size.spec.l0 << std::fixed
                      << std::setprecision(3) << std::setw(18) << perParticleStep << std::setw(12)
                      << perParticleStep / smallest << std::setprecision(1) << std::setw(12)
                      << meanIterations(log.str()) << std::setprecision(0) << std::setw(16)
                      << (peakResidentBytes() - baseline) / static_cast<double>(size.particles) << "\n"
                      << std::defaultfloat << std::flush;
        }
        return 0;
    } catch (const std::exception& error) {
        std::cerr << "benchmarkScaling: " << error.what() << "\n";
        return 1;
    }
}
