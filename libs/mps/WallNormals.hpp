#pragma once
// Description
//     The normal of every wall particle, estimated from the wall lattice alone, for the
//     projection form of the Neumann condition, which may only prescribe the pressure
//     gradient across a wall: the fluid slides along a wall freely.
//
//     A first-layer wall particle (type wall) sees wall particles on its own layer and
//     deeper ones on the solid side only, so
//         m_i = sum_j (r_i - r_j) w(|r_ij|) / sum_j w(|r_ij|)   (j wall or dummy, r < 1.5 l0)
//     points out of the solid; its direction is the normal. The radius takes the nearest
//     ring of the lattice, diagonals included, and no more: within a kernel radius a
//     floor particle beside a corner would already see the other wall, and lean. Deeper layers (type dummy) see
//     walls on both sides and have none: a wall's pressure is set across the surface that
//     its fluid partner faces (PressurePoisson.hpp), the normal of the first-layer particle
//     nearest to that fluid particle. In a corner this is the wall the fluid runs into;
//     the normal of the dummy's own nearest wall particle would be the corner's diagonal.
//     Where the estimate has no direction (|m| below a tenth of l0: a single wall layer
//     with no dummies behind it, the inner corner of two walls, where the fluid is to be
//     stopped both ways), the normal is zero.

#include "core/Types.hpp"
#include "mps/NeighbourList.hpp"

#include <span>
#include <vector>

namespace mps {

// normals[i]: the unit normal of first-layer wall particle i, pointing out of the solid;
// zero for other particles and where no direction is known. Weights w = re/r - 1, re = 1.5 l0.
void wallNormals(const NeighbourList& list, std::span<const Vector> positions, std::span<const label> types,
                 scalar l0, std::vector<Vector>& normals);

} // namespace mps
