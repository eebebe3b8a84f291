#include "numerics/models/Collision.hpp"

#include "numerics/Parallel.hpp"

#include <algorithm>

namespace mps::numerics {

Collision::Collision(const ModelSetup& setup)
    : rmin_(setup.coeffs.getOrDefault<scalar>("rmin", 0.85) * setup.kernel.l0)
{
    setup.coeffs.checkKeywords({"rmin"});
    if (!(rmin_ > 0)) {
        throw setup.coeffs.error("rmin", "rmin must be positive (in units of l0)");
    }
}

void Collision::collide(StepContext& context)
{
    const auto& list = context.neighbours;
    const auto& types = context.particles.type();
    const auto& x = context.particles.position();
    auto& u = context.particles.U();
    const auto count = static_cast<std::ptrdiff_t>(types.size());
    const scalar dt = context.deltaT;
    constexpr auto fluid = static_cast<label>(ParticleType::fluid);
    constexpr auto wall = static_cast<label>(ParticleType::wall);
    change_.assign(types.size(), Vector::Zero());
    // A pair closes by at most (|u_i| + |u_j|) dt in the step, so pairs farther apart than
    // rmin + 2 max|u| dt cannot collide: their cached distance rules them out before any
    // position or velocity is read (nearly every pair, while shifting keeps them ~l0 apart).
    scalar maxSpeed = 0;
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        if (types[i] == fluid || types[i] == wall) {
            maxSpeed = std::max(maxSpeed, u[i].norm());
        }
    }
    const scalar reach = (rmin_ + 2 * maxSpeed * dt) * (1 + 1e-9);
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        if (types[i] != fluid) {
            continue;
        }
        Vector du = Vector::Zero();
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            if (list.distances[k] > reach) {
                continue;
            }
            const auto j = list.indices[k];
            if (types[j] != fluid && types[j] != wall) {
                continue;
            }
            const Vector delta = x[j] - x[i];
            const scalar r = delta.norm();
            if (r == 0) {
                continue;
            }
            const Vector e = delta / r;
            const scalar vn = (u[j] - u[i]).dot(e);
            if (vn < 0 && r + vn * dt <= rmin_) {
                du += (types[j] == fluid ? 0.5 : 1.0) * vn * e;
            }
        }
        change_[i] = du;
    }
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        u[i] += change_[i];
    }
}

} // namespace mps::numerics
