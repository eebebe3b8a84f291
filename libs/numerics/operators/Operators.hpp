#pragma once
// Description
//     The MPS particle interaction model (Koshizuka & Oka 1996) on a compressed-row
//     neighbour list, each operator with its own support radius (pairs with r_ij < re):
//       number density  n_i = sum_j w(r_ij)
//       gradient        <grad phi>_i = d/n0 sum_j (phi_j - phi_i) (r_j - r_i) w / r_ij^2
//                       (minimumPressure: phi_i replaced by min(phi_i, min_j phi_j), the
//                       minimum taken over the neighbours in `minimumMask`, in the solver
//                       those whose pressure was solved, not set to 0 as surface or dry wall;
//                       hydrostaticMinimumPressure: by min(phi_i, min_j (phi_j + s r_ij)),
//                       s the hydrostatic slope, so only a drop steeper than s counts); with
//                       `correctiveMatrix` the sum is multiplied by the inverse of
//                       sum_j w r_ij r_ij^T / r_ij^2 instead of d/n0 (Khayyer & Gotoh 2011),
//                       exact for linear fields in any neighbourhood, one-sided included
//       Laplacian       <lap phi>_i = 2d/(n0 lambda) sum_j (phi_j - phi_i) w
//     `neighbourMask` says which particles take part as neighbours j (e.g. not dummies);
//     `targetMask` says for which particles i the operator is evaluated (others get 0).
//     Distances come from the neighbour list, directions from the positions given.

#include "core/Selector.hpp"
#include "core/Types.hpp"
#include "numerics/Mask.hpp"
#include "numerics/neighbours/NeighbourList.hpp"
#include "numerics/operators/KernelConstants.hpp"

#include <span>

namespace mps::numerics {

// system/mpsSchemes `gradient` (solver/MpsSchemes.hpp says what each does).
enum class GradientScheme { standard, minimumPressure, hydrostaticMinimumPressure };
const Selector<GradientScheme>& gradientSchemes();

void numberDensity(const NeighbourList& list, scalar re, Mask neighbourMask,
                   std::span<scalar> n);

// How the gradient is formed: `hydrostaticSlope` is the s of hydrostaticMinimumPressure,
// in the solver rho |f|, the steepest pressure gradient of water at rest.
struct GradientForm {
    GradientScheme scheme = GradientScheme::standard;
    bool correctiveMatrix = false;
    scalar hydrostaticSlope = 0;
};

void gradient(const NeighbourList& list, const KernelConstants& kernel, const GradientForm& form,
              std::span<const Vector> positions, std::span<const scalar> phi, Mask neighbourMask,
              Mask minimumMask, Mask targetMask, std::span<Vector> result);

// <div u>_i = d/n0 sum_j (u_j - u_i).(r_j - r_i) w / r_ij^2 over the gradient's radius, or
// with `correctiveMatrix` the trace of the corrected velocity gradient: exact for linear
// velocity fields in truncated neighbourhoods too.
void divergence(const NeighbourList& list, const KernelConstants& kernel, bool correctiveMatrix,
                std::span<const Vector> positions, std::span<const Vector> u, Mask neighbourMask,
                Mask targetMask, std::span<scalar> result);

void laplacian(const NeighbourList& list, const KernelConstants& kernel,
               std::span<const scalar> phi, Mask neighbourMask, Mask targetMask,
               std::span<scalar> result);

void laplacian(const NeighbourList& list, const KernelConstants& kernel,
               std::span<const Vector> phi, Mask neighbourMask, Mask targetMask,
               std::span<Vector> result);

} // namespace mps::numerics
