#pragma once
// Description
//     Free-surface detection on the predicted positions (stage "free surface"), by
//     number density (n*_i < beta n0) or by the covered-circle test of the paper, a
//     simplified Koh, Gao & Luo (2012): a circle of radius R around particle i is sampled
//     at `points` equally spaced points; the particle is interior when every point lies
//     within the cover radius rc of some neighbour, otherwise it is on the free surface.
//     A neighbour at distance d and direction phi covers the arc |theta - phi| <= alpha with
//     cos(alpha) = (R^2 + d^2 - rc^2) / (2 R d) (law of cosines), so each neighbour marks a
//     range of points instead of being tested against all of them; the result is that of
//     the point-by-point test. In 3D the circle becomes a sphere of radius R sampled at
//     `points` points of a Fibonacci lattice (coveredSpherePoints), and a neighbour covers
//     the cap u.e >= cos(alpha) around its direction e, with the same alpha and cover rule.
//
//     `neighbours` (a fraction; 0, no count, in these settings, and 0.9 in the solver's
//     default method: MpsSchemes.hpp) adds a neighbour count to either test, as PolyMPS
//     does: a fluid particle with at least `neighbours` N0 neighbours within
//     `neighbourRadius` (N0: a full lattice's count there; neighbours: the particles that
//     cover circles, those of the number density) is interior whatever the test says, a
//     wall particle only with all N0. Where water is drawn apart or churns against a wall,
//     n* dips below beta n0 for a step at particles well inside it; the count keeps them
//     from becoming p = 0 holes. Most of a wall particle's neighbours are its own wall (8
//     of 12 in 2D on a flat wall), so only a full count tells that its wet side is full;
//     with 0.9 N0 on wall particles too a floating box's heave came out overdamped. The
//     cheaper of the two decides first: the count runs on the particles the number-density
//     test flags, and the covered circle only on those the count does not keep (the same
//     flags; on the dam break the covered circle then costs 0.04 us per particle-step
//     instead of 0.97). With the count, the covered circle decides the fluid particles it
//     leaves and the number density the wall particles: a wall particle's circle is
//     covered by its own wall above the water line too, so the circle cannot see the water
//     end beside it (a thin floating box's water-line row, kept interior, took the density
//     deficit's negative pressure into the box and the box sank below its draft).
//
// Usage (system/mpsSchemes)
//     freeSurface        numberDensity;    // numberDensity (default) | coveredCircle
//     freeSurfaceCoeffs  { beta 0.97; circleRadius 1.0; coverRadius 0.75; points 360;   // 0.9 in 3D
//                          neighbours 0.9; neighbourRadius 2.1; }

#include "core/Selector.hpp"
#include "numerics/Mask.hpp"
#include "numerics/neighbours/NeighbourList.hpp"
#include "numerics/operators/KernelConstants.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace mps::numerics {

enum class FreeSurfaceScheme { numberDensity, coveredCircle };
const Selector<FreeSurfaceScheme>& freeSurfaceSchemes();

struct FreeSurfaceSettings {
    FreeSurfaceScheme scheme = FreeSurfaceScheme::numberDensity;
    scalar beta = 0.97;
    scalar circleRadius = 1.0;  // in l0
    scalar coverRadius = 0;     // in l0; 0: the dimension's (defaultCoverRadius)
    int points = 360;
    scalar neighbours = 0;       // fraction of a full neighbourhood; 0: no count rule
    scalar neighbourRadius = 0;  // in l0; 0: the number-density radius
};

// The cover radius in l0 unless one is given: 0.75 in 2D (the paper's), 0.9 in 3D, where on
// a perfect cubic lattice the sphere of radius 1 l0 has points 0.765 l0 from every
// neighbour (in 2D the worst point is 0.52 l0 from one).
scalar defaultCoverRadius(int dimension);

// `points` nearly evenly spread unit vectors: the 3D test's points on its sphere.
std::vector<Vector> coveredSpherePoints(int points);

// Sets flags[i] = 1 for each candidate particle found on the free surface, 0 otherwise.
// `n` is the number density (numberDensity test); `coverMask` the particles that may cover
// a circle (coveredCircle test) and that the neighbour count counts; `fluid` the particles
// the count keeps interior at `neighbours` N0 (the others at N0). Returns the number of
// free-surface particles.
std::size_t detectFreeSurface(const FreeSurfaceSettings& settings, const KernelConstants& kernel,
                              const NeighbourList& list, std::span<const Vector> positions,
                              std::span<const scalar> n, Mask candidates, Mask coverMask, Mask fluid,
                              std::span<std::uint8_t> flags);

} // namespace mps::numerics
