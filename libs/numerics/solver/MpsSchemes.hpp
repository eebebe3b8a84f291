#pragma once
// Description
//     The numerical choices of a run, read from system/mpsSchemes. Every entry is
//     optional. The defaults are the one default method (docs/solver.md, "The default
//     method"): the paper's projection, its density-error compensation and shifting, with
//     the mixed divergence source, a 2.1 l0 Laplacian, the corrective matrix, the
//     hydrostatic minimum-pressure gradient and standard walls with dummy layers; it meets
//     every bound of the stability suite. The paper's schemes exactly as written are the
//     named set etc/caseDicts/paper.
//
//     gradient: `minimumPressure` replaces p_i by the minimum pressure of the
//     neighbourhood (Koshizuka & Oka 1996), so every pair pushes particles apart and the
//     tensile instability of the `standard` form (p_j - p_i) cannot clump particles in
//     violent flows; `standard` is the plain operator, exact for linear fields.
//     `hydrostaticMinimumPressure` (default) takes min(p_i, min_j (p_j + rho |f| r_ij)), f the body
//     force (less the walls' acceleration): a neighbour counts as low only where the
//     pressure falls faster than at rest. Water at rest then feels the standard gradient,
//     whereas the plain minimum turns the hydrostatic drop rho g l0 to the row above into
//     a spring that holds every particle to its lattice site and keeps still water
//     trembling; at an impact, where the pressure falls by far more than rho g r_ij, the
//     pairs still repel.
//
//     gradientCorrection: `yes` multiplies the gradient by Khayyer & Gotoh's (2011) corrective
//     matrix, making it exact for linear fields on one-sided neighbourhoods: the top row of
//     still water is then carried by rho g instead of about half of it. On by default (the
//     paper's operator is without it); it costs a 2x2 (3x3) inverse per particle.
//
//     freeSurface: `numberDensity` (default) flags n*_i < beta n0; `coveredCircle` (the
//     paper's simplified Koh, Gao & Luo 2012 test) puts a circle of radius circleRadius
//     around the particle, discretised by `points` points, and flags the particle when a
//     point lies farther than coverRadius from every neighbour. circleRadius = 1 l0 and
//     coverRadius = 0.75 l0: on a perfect lattice the worst interior point is 0.518 l0 from
//     a neighbour (margin for disorder), and the point above a top-row particle is at
//     least 1 l0 from any particle of its own row (clearly uncovered). In 3D the circle is
//     a sphere (numerics/freeSurface/FreeSurface.hpp) and coverRadius 0.9 l0 by default:
//     on a cubic lattice the sphere's worst point is 0.765 l0 from every neighbour.
//     With water's compressibility on p the covered circle halved the dam break's P1 noise
//     (0.25 against 0.47); with the default's compressibility term the two are alike (0.13
//     and 0.14), and the covered circle took a particle to 2.1 sqrt(2 g H) in the stability
//     suite's unshifted dam break (bound 2; the number density 1.4), so the cheaper test is
//     the default.
//     `neighbours` (default 0.9) keeps interior every fluid particle with at least that
//     fraction of a full lattice's neighbours within `neighbourRadius` (default the
//     number-density radius, 2.1 l0): 11 of 12 in 2D, 29 of 32 in 3D, clear of a wall
//     corner's 27; the test runs only on the particles the count leaves, and with the
//     covered circle the wall particles it leaves are tested by number density (a wall
//     particle's circle is covered by its own wall above the water line too). Without it
//     a pair drawn apart inside still water becomes a p = 0 hole that sucks its neighbours
//     in: the 2D tank at l0 = 0.005 m broke up at its bed after 1.25 s. A wall particle
//     needs a full neighbourhood (most of its neighbours are its own wall); the count keeps the wetted impact wall's particles
//     from flickering to p = 0 (the dam break's P1 noise 0.66 to 0.47-0.50), where 0.9 on
//     them too overdamped a floating box's heave (docs/history.md, "Issue 16, eighth and
//     ninth measurements"). `neighbours 0` is the plain test (the paper's).
//
//     wallBoundary: `neumann` (the paper's) gives the single wall layer the
//     pressure p_w = p_f + rho (f - a_wall).(r_w - r_f) of its nearest fluid particle f;
//     dummies take no part. `neumannLayers` applies the same condition to every wall layer
//     the case has (wall and dummy particles alike): all of them count in the number density
//     and in the operators, so fluid beside a wall keeps a full neighbourhood, which the
//     single layer cannot give the 4 l0 Laplacian. A wall particle whose nearest fluid particle is on the free
//     surface is dry: p = 0, like the surface (extrapolated upwards from p_f = 0 it would
//     be negative and suck the water line towards the wall). `dummyParticles` (default) is the standard treatment: wall
//     particles solve the pressure equation, dummy layers only count in number density.
//
//     clampNegativePressure: `yes` (default) sets negative pressures from the solve to zero,
//     as Koshizuka & Oka's MPS does. The source rho (n0 - n*)/(n0 dt^2) turns the small
//     number-density deficit of particles just below the free surface (and, with Neumann
//     walls, beside walls) into large negative pressures; with the minimum-pressure
//     gradient every pair repels, so a surface particle next to such a sink is thrown
//     outwards and the surface blows up within a few hundred steps. The liquid carries no
//     tension, so zero is the physical floor.
//
//     pressureEquation: `relaxation` gamma multiplies the source, gamma rho (n0 - n*)/(n0 dt^2),
//     and `compressibility` alpha (1/Pa) adds the artificial compressibility term
//     -(rho alpha / dt^2) (p_i - pMean_i) to each row (Koshizuka's reference MPS code has
//     it on p_i, with alpha 0.45e-9, the compressibility of water). The 1/dt^2 source turns
//     any number-density error into a pressure pulse; relaxing it lets the compression
//     build up over several steps, and the compressibility term makes the matrix
//     diagonally dominant. gamma = 1, alpha = 0 is the bare equation of the paper.
//     Default alpha 1e-6, a sound speed 1/sqrt(rho alpha) = 32 m/s, about ten times the
//     speeds of the tutorials' flows (PolyMPS's value): the term screens the pressure's
//     response to a particle's source beyond c dt, about 2 l0, where the incompressible
//     equation spreads it over the whole water, and the step-to-step noise of the dam
//     break's wall pressure at P1 falls from 0.47 to 0.14 rho g H. On p_i itself such an
//     alpha holds still water compressed by alpha p / gamma (6 % at the bed of a 0.3 m
//     tank, the bed reading 4 % low); `compressibilityMeanTime` tau (s, default 0.1) makes
//     the term act on p_i minus its exponential moving mean over tau (the particle field
//     pMean, written with the fields for restarts), so that steady water is not
//     compressed: the term acts on what changes faster than tau. The first step solves
//     without it and its pressure starts the mean; the term then grows to full strength
//     over 3 tau. A tau shorter than a few acoustic periods of the water (4 H / c) makes
//     still water ring (0.01 s: the 0.3 m tank's bed swings by 90 %); 0 gives the term on
//     p_i. Deeper or faster flows need a smaller alpha: 1/(rho (10 U)^2).
//     `divergenceSource yes` adds the projection's velocity-divergence source (rho/dt) div u*
//     (Tanaka & Masunaga's mixed source, used with a small relaxation such as 0.01) and
//     writes the Neumann wall condition in the same projection form,
//     p_w - p_f = (rho/dt) (u*_f - u_w).(r_w - r_f); walls then stay out of div u*. The
//     centred divergence, like n*, does not see rows moving against each other, but unlike
//     n* it is zero for a fluid at rest whatever its neighbourhood, so surface and wall
//     truncation no longer drive pressure. On by default, with relaxation 0.05 (the paper's
//     source alone is `divergenceSource no; relaxation 1`). With it,
//     `relaxation 0` drops the density term; with `densityErrorCompensation no` as well, the
//     step is the exact projection of incompressible flow, in which n is free to drift.
//
//     domain: the region particles may occupy, with its open faces (Domain.hpp).
//
// Usage
//     supportRadii              { numberDensity 2.1; gradient 2.1; laplacian 2.1; } // in l0
//     gradient                  hydrostaticMinimumPressure;   // standard | minimumPressure | hydrostaticMinimumPressure
//     gradientCorrection        yes;
//     freeSurface               numberDensity;     // numberDensity | coveredCircle
//     freeSurfaceCoeffs         { beta 0.97; circleRadius 1.0; coverRadius 0.75; points 360;
//                                 neighbours 0.9; neighbourRadius 2.1; }
//     wallBoundary              dummyParticles;    // neumann | neumannLayers | dummyParticles
//     densityErrorCompensation  yes;
//     clampNegativePressure     yes;
//     pressureEquation          { relaxation 0.05; compressibility 1e-6; compressibilityMeanTime 0.1;
//                                 divergenceSource yes; }
//     neighbourSearch           smallCellVerlet;
//     neighbourSearchCoeffs     { skin 0.5; }      // in l0
//     domain                    { min (-0.1 -0.1 0); max (1.7 1.0 0); open (yMax); }   // optional

#include "core/Dictionary.hpp"
#include "core/Selector.hpp"
#include "core/Types.hpp"
#include "numerics/freeSurface/FreeSurface.hpp"
#include "numerics/neighbours/NeighbourSearch.hpp"
#include "numerics/operators/KernelConstants.hpp"
#include "numerics/operators/Operators.hpp"
#include "numerics/solver/Domain.hpp"
#include "numerics/walls/WallTreatment.hpp"

#include <optional>
#include <string>

namespace mps::numerics {

struct MpsSchemes {
    SupportRadii radii;
    GradientScheme gradient = GradientScheme::hydrostaticMinimumPressure;
    bool gradientCorrection = true;  // Khayyer & Gotoh corrective matrix
    FreeSurfaceSettings freeSurface{.neighbours = 0.9};
    WallTreatment::Constructor::Function wallBoundary = nullptr;  // read() sets it (default dummyParticles)
    bool densityErrorCompensation = true;
    bool clampNegativePressure = true;
    scalar sourceRelaxation = 0.05;
    scalar compressibility = 1e-6;  // 1/Pa
    scalar compressibilityMeanTime = 0.1;  // s; 0: the compressibility term acts on p itself
    bool divergenceSource = true;
    NeighbourSearch::Constructor::Function neighbourSearch = nullptr;  // read() sets it (default smallCellVerlet)
    scalar skin = 0.5;  // in l0
    std::optional<Domain> domain;  // the lattice's default when absent (Domain.hpp)

    // The compressibility term acts on p minus its moving mean (pMean).
    bool compressibilityAgainstMean() const { return compressibility > 0 && compressibilityMeanTime > 0; }

    // An empty dictionary gives the defaults.
    static MpsSchemes read(const Dictionary& dict);
};


} // namespace mps::numerics
