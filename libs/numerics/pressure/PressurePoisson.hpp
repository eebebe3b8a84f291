#pragma once
// Description
//     Assembly of the pressure Poisson equation at the predicted positions (stage
//     "assembly"):
//         <lap p>_i - (rho alpha / dt^2) (p_i - pRef_i) = gamma rho (n0 - n*_i) / (n0 dt^2) + ECS_i
//     for every particle that solves it (walls/WallTreatment.hpp: fluid, and with the
//     standard treatment wall particles) and is not on the free surface (p = 0 there);
//     pRef_i is 0, or the pressure's moving mean (solver/MpsSchemes.hpp, compressibilityMeanTime).
//     The Neumann wall pressures (walls/NeumannWalls.hpp) are not unknowns of the linear
//     system: each is its fluid partner's plus a known jump, p_w = p_f + c_w, substituted
//     into the fluid rows that see the wall (the Laplacian coefficient of p_w moves to
//     p_f's column, a_iw c_w to the source). The solution is the same as with a row per
//     wall; the system is smaller and BiCGSTAB needs about 8 % fewer iterations
//     (docs/history.md). scatter() writes the wall pressures from their partners.

#include "core/Types.hpp"
#include "numerics/neighbours/NeighbourList.hpp"
#include "numerics/operators/KernelConstants.hpp"
#include "numerics/pressure/PressureSolver.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace mps::numerics {

struct PressureEquationInput {
    const NeighbourList& neighbours;        // at the predicted positions
    std::span<const Vector> positions;      // predicted
    std::span<const label> types;           // ParticleType values
    std::span<const scalar> numberDensity;  // n*, radius reNumberDensity
    std::span<const std::uint8_t> freeSurface;
    std::span<const scalar> compensation;   // ECS_i, or empty when switched off
    std::span<const scalar> velocityDivergence;  // div u*: (rho/dt) div u* joins the source; or empty
    std::span<const Vector> velocities;          // u*, for the projection form of the Neumann walls
    scalar rho = 1000;
    scalar deltaT = 0;
    scalar sourceRelaxation = 1;  // gamma on rho (n0 - n*)/(n0 dt^2)
    scalar compressibility = 0;   // alpha: -(rho alpha/dt^2) (p_i - pRef_i) on the Laplacian rows
    Vector bodyForce = Vector::Zero();      // f, for the Neumann walls
    std::span<const Vector> wallAccelerations;  // per particle, a_wall of moving walls; empty when all rest
    std::span<const scalar> compressibilityReference;  // pRef per particle; empty: 0
};

struct PressureSystem {
    SparseMatrix matrix;
    DenseVector source;
    std::vector<std::int64_t> unknownOf;   // per particle: row index, or -1 (not an unknown)
    std::vector<std::uint32_t> particleOf; // per row: the particle
    std::vector<std::int64_t> partnerOf;   // per particle: a Neumann wall's partner, or -1
    std::vector<scalar> wallJump;          // per particle: c_w of p_w = p_f + c_w
    // The assembly's row bounds, kept from step to step so that no step allocates them again.
    struct Scratch {
        std::vector<int> rowStart;  // per row: where its entries start, at most one per neighbour
        std::vector<int> used;      // per row: its entries once those of one column are summed
    } scratch;

    std::size_t size() const { return particleOf.size(); }
    // True where the pressure comes from the solve: an unknown or a Neumann wall of one.
    bool solved(std::size_t i) const { return unknownOf[i] >= 0 || partnerOf[i] >= 0; }
    // Initial guess from a pressure field; the solution back into it (Neumann walls from
    // their partners, p = 0 elsewhere off the system).
    DenseVector gather(std::span<const scalar> p) const;
    void scatter(const DenseVector& x, std::span<scalar> p) const;
};

class WallTreatment;

// `walls` has its masks updated for these particles.
void assemblePressureSystem(const KernelConstants& kernel, WallTreatment& walls, const PressureEquationInput& input,
                            PressureSystem& system);

} // namespace mps::numerics
