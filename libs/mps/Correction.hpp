#pragma once
// Description
//     The implicit half of the projection (stage "correction"), on fluid particles, with
//     the pressure gradient evaluated at the predicted positions r*:
//         u^(n+1) = u* - dt <grad p^(n+1)> / rho,    r^(n+1) = r^n + dt u^(n+1)
//     (equivalently r^(n+1) = r* - dt^2 <grad p> / rho). `pressureGradient` receives the
//     gradient used, for checks and output.

#include "core/ParticleFields.hpp"
#include "mps/KernelConstants.hpp"
#include "mps/MpsSchemes.hpp"
#include "mps/NeighbourList.hpp"
#include "mps/Operators.hpp"

#include <span>

namespace mps {

void correct(ParticleFields& particles, const NeighbourList& neighbours,
             const KernelConstants& kernel, GradientScheme scheme, scalar rho, scalar deltaT,
             std::span<const Vector> startPositions, Mask neighbourMask, Mask fluidMask,
             std::span<Vector> pressureGradient);

} // namespace mps
