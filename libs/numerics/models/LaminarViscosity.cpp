#include "numerics/models/LaminarViscosity.hpp"

#include "numerics/models/RigidBodies.hpp"
#include "numerics/operators/Operators.hpp"

#include <cmath>

namespace mps::numerics {

LaminarViscosity::LaminarViscosity(const ModelSetup& setup)
{
    const Dictionary properties = setup.simulationCase.readConstant("physicalProperties");
    nu_ = properties.get<scalar>("nu");
    if (!(nu_ >= 0)) {
        throw properties.error("nu", "kinematic viscosity nu must not be negative");
    }
    wallForces_ = !RigidBodies::declaredBodies(setup.simulationCase).empty();
}

void LaminarViscosity::addAcceleration(StepContext& context, std::span<Vector> acceleration)
{
    const auto& types = context.particles.type();
    const std::size_t count = types.size();
    neighbourMask_.resize(count);
    targetMask_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        targetMask_[i] = types[i] == static_cast<label>(ParticleType::fluid);
        neighbourMask_[i] = types[i] != static_cast<label>(ParticleType::dummy);
    }
    laplacianU_.resize(count);
    laplacian(context.neighbours, context.kernel, std::span<const Vector>(context.particles.U()),
              neighbourMask_, targetMask_, laplacianU_);
    for (std::size_t i = 0; i < count; ++i) {
        acceleration[i] += nu_ * laplacianU_[i];
    }
    if (!wallForces_) {
        return;
    }
    // The reaction on each wall particle j of what it does to the fluid: the fluid's pairs
    // (i, j) give i the force m nu L w_ij (u_j - u_i), so j takes m nu L sum_i w_ij (u_i - u_j),
    // the Laplacian at j over its fluid neighbours, with m = rho l0^d.
    for (std::size_t i = 0; i < count; ++i) {
        const bool fluid = types[i] == static_cast<label>(ParticleType::fluid);
        targetMask_[i] = types[i] == static_cast<label>(ParticleType::wall);
        neighbourMask_[i] = fluid;
    }
    laplacian(context.neighbours, context.kernel, std::span<const Vector>(context.particles.U()),
              neighbourMask_, targetMask_, laplacianU_);
    const scalar mass = context.rho * std::pow(context.kernel.l0, context.kernel.dimension);
    auto& force = context.particles.add<Vector>(RigidBodies::viscousForceField);
    for (std::size_t j = 0; j < count; ++j) {
        force[j] = targetMask_[j] ? Vector(mass * nu_ * laplacianU_[j]) : Vector::Zero();
    }
}

} // namespace mps::numerics
