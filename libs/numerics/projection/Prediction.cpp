#include "numerics/projection/Prediction.hpp"

#include "numerics/Parallel.hpp"

namespace mps::numerics {

void predict(ParticleFields& particles, Mask fluid, scalar deltaT, const Vector& bodyForce,
             std::span<const Vector> acceleration, std::span<Vector> startPositions)
{
    auto& x = particles.position();
    auto& u = particles.U();
    const auto count = static_cast<std::ptrdiff_t>(x.size());
    // Split by the fluid particles, as the correction and shifting split theirs, so that each
    // thread updates the positions and velocities it wrote last.
#pragma omp parallel if (count > parallelThreshold)
    {
        const auto [begin, end] = balancedRange(count, fluid);
        for (std::ptrdiff_t i = begin; i < end; ++i) {
            startPositions[i] = x[i];
            if (fluid[i]) {
                u[i] += deltaT * (bodyForce + (acceleration.empty() ? Vector::Zero() : acceleration[i]));
                x[i] += deltaT * u[i];
            }
        }
    }
}

} // namespace mps::numerics
