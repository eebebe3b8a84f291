#include "mps/models/Shifting.hpp"

#include "mps/Parallel.hpp"

namespace mps {

Shifting::Shifting(const ModelSetup& setup)
    : r0_(setup.coeffs.getOrDefault<scalar>("r0", 0.99) * setup.kernel.l0),
      correctVelocity_(setup.coeffs.getOrDefault<bool>("correctVelocity", false))
{
    setup.coeffs.checkKeywords({"r0", "correctVelocity"});
    if (!(r0_ > 0) || r0_ > setup.kernel.maxRadius()) {
        throw setup.coeffs.error("r0", "r0 must be positive and within the largest support "
                                       "radius (in units of l0)");
    }
}

void Shifting::shift(StepContext& context)
{
    const auto& list = context.neighbours;
    const auto& types = context.particles.type();
    auto& x = context.particles.position();
    const auto count = static_cast<std::ptrdiff_t>(types.size());
    constexpr auto fluid = static_cast<label>(ParticleType::fluid);
    constexpr auto dummy = static_cast<label>(ParticleType::dummy);
    change_.assign(types.size(), Vector::Zero());
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        if (types[i] != fluid) {
            continue;
        }
        Vector dr = Vector::Zero();
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            if (types[j] == dummy) {
                continue;
            }
            const Vector away = x[i] - x[j];
            const scalar r = away.norm();
            if (r > 0 && r <= r0_) {
                dr += (0.5 * (r0_ - r) / r) * away;
            }
        }
        change_[i] = dr;
    }
    auto& u = context.particles.U();
    const scalar rate = correctVelocity_ ? 1 / context.deltaT : 0;
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        x[i] += change_[i];
        u[i] += rate * change_[i];
    }
}

} // namespace mps
