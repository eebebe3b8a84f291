#include "numerics/models/Shifting.hpp"

#include "numerics/Parallel.hpp"
#include "numerics/walls/WallNormals.hpp"

#include "core/Selector.hpp"

#include <algorithm>

namespace mps::numerics {

namespace {

const Selector<ShiftVelocity>& shiftVelocities()
{
    static const Selector<ShiftVelocity> table("shifting velocity", {
        {"unchanged", ShiftVelocity::unchanged},
        {"displacement", ShiftVelocity::displacement},
        {"approach", ShiftVelocity::approach},
    });
    return table;
}

} // namespace

Shifting::Shifting(const ModelSetup& setup)
    : r0_(setup.coeffs.getOrDefault<scalar>("r0", 0.99) * setup.kernel.l0), velocity_(shiftVelocities().select(setup.coeffs, "velocity", "approach"))
{
    setup.coeffs.checkKeywords({"r0", "velocity"});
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
    auto& u = context.particles.U();
    const scalar dt = context.deltaT;
    const auto count = static_cast<std::ptrdiff_t>(types.size());
    constexpr auto fluid = static_cast<label>(ParticleType::fluid);
    constexpr auto dummy = static_cast<label>(ParticleType::dummy);
    shift_.assign(types.size(), Vector::Zero());
    velocityChange_.assign(types.size(), Vector::Zero());
    if (velocity_ == ShiftVelocity::approach) {
        wallNormals(list, x, types, context.kernel.l0, normals_);
    }
    fluid_.resize(types.size());
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        fluid_[i] = types[i] == fluid;
    }
#pragma omp parallel if (count > parallelThreshold)
    {
        const auto [begin, end] = balancedRange(count, fluid_);
        for (std::ptrdiff_t i = begin; i < end; ++i) {
            if (!fluid_[i]) {
                continue;
            }
            Vector dr = Vector::Zero();
            Vector du = Vector::Zero();
            Vector wallStop = Vector::Zero();  // the largest approach across a wall surface within r0
            scalar wallStopSpeed = 0;
            for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                const auto j = list.indices[k];
                if (types[j] == dummy) {
                    continue;
                }
                const Vector away = x[i] - x[j];
                const scalar r = away.norm();
                if (!(r > 0 && r <= r0_)) {
                    continue;
                }
                dr += (0.5 * (r0_ - r) / r) * away;
                if (velocity_ != ShiftVelocity::approach) {
                    continue;
                }
                const scalar limit = (r0_ - r) / dt;
                if (types[j] == fluid) {
                    // Along the line of centres, half each: j takes its half when its loop meets the pair.
                    const Vector e = away / r;
                    const scalar closing = -(u[i] - u[j]).dot(e);
                    if (closing > 0) {
                        du += 0.5 * std::min(closing, limit) * e;
                    }
                    continue;
                }
                // A wall stops the approach across its surface only, once, and lets the water
                // slide along it (along the line of centres it acted as friction on the bed and
                // held a dam-break surge back by 7 %); where its normal is unknown (a corner, an
                // edge) along the line of centres. The wall is taken at rest: a moving wall
                // pushes the water by its pressure alone, which the body's force counts.
                const Vector& n = normals_[j];
                if (n.squaredNorm() == 0) {
                    const Vector e = away / r;
                    const scalar closing = std::min(-u[i].dot(e), limit);
                    if (closing > 0) {
                        du += closing * e;
                    }
                    continue;
                }
                const scalar closing = std::min(-u[i].dot(n), limit);
                if (closing > wallStopSpeed) {
                    wallStopSpeed = closing;
                    wallStop = closing * n;
                }
            }
            shift_[i] = dr;
            velocityChange_[i] = velocity_ == ShiftVelocity::displacement ? Vector(dr / dt) : Vector(du + wallStop);
        }
    }
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        x[i] += shift_[i];
        u[i] += velocityChange_[i];
    }
}

} // namespace mps::numerics
