#pragma once
// Description
//     Mass, centre of mass and inertia of a rigid body made of particles. Each particle
//     stands for one lattice cell of side l0 and uniform density, so the inertia is the
//     point masses' sum m (r.r I - r r^T) plus every cell's own inertia about its centre:
//     a cube, m l0^2/6 on the diagonal, in 3D; in 2D a square in the x-y plane, m l0^2/12
//     about x and y and m l0^2/6 about z. A box filled with cells then has exactly the
//     inertia of the continuous box, whatever the lattice spacing.
//
// Usage
//     const MassProperties body = massProperties(positions, rho * std::pow(l0, dimension), l0, dimension);

#include "core/Types.hpp"

#include <Eigen/Core>
#include <span>

namespace mps::numerics {

struct MassProperties {
    scalar mass = 0;                                   // kg
    Vector centreOfMass = Vector::Zero();              // m
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); // about the centre of mass, world axes of the
                                                       // reference configuration (kg m^2)
};

// The mass properties of particles of `particleMass` each at `positions` (at least one).
MassProperties massProperties(std::span<const Vector> positions, scalar particleMass, scalar l0, int dimension);

} // namespace mps::numerics
