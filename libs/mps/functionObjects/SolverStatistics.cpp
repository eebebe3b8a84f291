#include "mps/functionObjects/SolverStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace mps {

SolverStatistics::SolverStatistics(const FunctionObjectSetup& setup)
    : FunctionObject(setup.name), interval_(setup.dict.getOrDefault<label>("interval", 1))
{
    setup.dict.checkKeywords({"type", "interval"});
    if (interval_ < 1) {
        throw setup.dict.error("interval", "interval must be at least 1 (steps)");
    }
    const auto folder = setup.simulationCase.postProcessing() / setup.name / setup.startTimeName;
    std::filesystem::create_directories(folder);
    const auto file = folder / "solverStatistics.dat";
    out_.open(file);
    if (!out_) {
        throw Error("cannot write " + file.string());
    }
    out_ << "# time step deltaT particles freeSurface maxSpeed maxPressure minPairDistance "
            "densityDeviation\n";
    out_.precision(10);
}

void SolverStatistics::execute(const SolverState& state)
{
    if (state.step % interval_ != 0) {
        return;
    }
    const auto& types = state.particles.type();
    const auto& x = state.particles.position();
    const auto& u = state.particles.U();
    const auto& p = state.particles.p();
    const auto& list = state.neighbours;
    constexpr auto fluid = static_cast<label>(ParticleType::fluid);
    constexpr auto wall = static_cast<label>(ParticleType::wall);
    scalar maxSpeed = 0;
    scalar maxPressure = 0;
    scalar minDistance = std::numeric_limits<scalar>::max();
    scalar deviation = 0;
    std::size_t interior = 0;
    std::size_t surface = 0;
    for (std::size_t i = 0; i < types.size(); ++i) {
        if (types[i] != fluid) {
            continue;
        }
        maxSpeed = std::max(maxSpeed, u[i].norm());
        maxPressure = std::max(maxPressure, p[i]);
        surface += state.freeSurface[i];
        if (!state.freeSurface[i]) {
            deviation += std::abs(state.numberDensity[i] - state.kernel.n0) / state.kernel.n0;
            ++interior;
        }
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            if (types[j] == wall || (types[j] == fluid && j > i)) {
                minDistance = std::min(minDistance, (x[j] - x[i]).norm());
            }
        }
    }
    out_ << state.time << ' ' << state.step << ' ' << state.deltaT << ' ' << types.size() << ' '
         << surface << ' ' << maxSpeed << ' ' << maxPressure << ' '
         << minDistance / state.kernel.l0 << ' ' << (interior ? deviation / interior : 0.0)
         << '\n';
}

} // namespace mps
