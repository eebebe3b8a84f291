#pragma once
// Description
//     The lattice sites a closed triangulated surface (TriangleSurface.hpp) encloses in 3D:
//     a site is inside when the z column of lattice sites through it crosses the surface
//     an odd number of times below it (so a shell inside a shell makes a hollow solid).
//
//     Where a column meets an edge or a corner of the surface the crossings are counted
//     exactly: the points are snapped to 2^-24 l0 in the xy plane, where the columns'
//     centres lie exactly, the test whether a column passes through a triangle is made in
//     integers, and a column through an edge is taken as moved by (e, e^2) (e -> 0+,
//     simulation of simplicity), so it passes through exactly one of the two triangles
//     that share the edge where the surface goes through and through both or neither where
//     it folds over. Snapping moves the surface by at most 4.3e-8 l0, well within the
//     lattice's tolerance, and sites within the tolerance of a crossing are left out.

#include "geometry/Lattice.hpp"
#include "geometry/TriangleSurface.hpp"

#include <vector>

namespace mps::geometry {

// The surface's points must lie within 2^31 l0 of the lattice's origin along x and y, as
// lattice indices (32 bits) do.
std::vector<LatticeIndex> enclosedSites(const TriangleSurface& surface, const Lattice& lattice);

} // namespace mps::geometry
