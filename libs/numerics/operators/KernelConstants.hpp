#pragma once
// Description
//     The per-operator support radii and the lattice constants that normalise each
//     operator, computed once per run from the case's spacing l0 and radii (in l0):
//     number density (and the source term of the pressure equation) with re_n, the
//     gradient with re_grad (normalised by its own n0), the Laplacian with re_lap
//     (normalised by its own n0 and lambda). A pair enters an operator when r_ij < re.
//
// Usage (system/mpsSchemes)
//     supportRadii { numberDensity 2.1; gradient 2.1; laplacian 2.1; }   // in l0 (the paper's Laplacian: 4.0)

#include "core/Types.hpp"

namespace mps::numerics {

struct SupportRadii {
    scalar numberDensity = 2.1;  // in units of l0
    scalar gradient = 2.1;
    scalar laplacian = 2.1;
};

struct KernelConstants {
    int dimension = 2;
    scalar l0 = 0;

    scalar reNumberDensity = 0;  // absolute radii, in metres
    scalar reGradient = 0;
    scalar reLaplacian = 0;

    scalar n0 = 0;               // reference number density at reNumberDensity
    scalar n0Gradient = 0;       // n0 at reGradient
    scalar n0Laplacian = 0;      // n0 at reLaplacian
    scalar lambdaLaplacian = 0;  // lambda at reLaplacian, in m^2

    // The largest radius any operator needs: the neighbour search's radius.
    scalar maxRadius() const;

    static KernelConstants make(int dimension, scalar l0, const SupportRadii& radiiInL0);
};

// The number of lattice points within `radius` (in units of l0, strictly) of a lattice
// point, the point itself not counted: a full neighbourhood.
int latticeNeighbourCount(int dimension, scalar radiusInL0);

} // namespace mps::numerics
