#pragma once
// Description
//     How the solid walls enter the method (system/mpsSchemes `wallBoundary`), one class per
//     treatment, selected by name:
//       neumann          NeumannWall (the paper's, the default): the first wall layer takes
//                        its pressure from the Neumann condition; dummies take no part
//       neumannLayers    NeumannLayers: the same condition on every wall layer the case has,
//                        dummies included, all counting in the number density and the
//                        operators, so fluid beside a wall keeps a full neighbourhood
//       dummyParticles   DummyParticleWalls: the standard treatment; wall particles solve
//                        the pressure equation like fluid, dummies only count in the
//                        number density; the matrix stays symmetric
//     A treatment says, by particle type (fluid, wall, dummy), which particles take part in
//     each stage (its masks) and which solve the pressure equation, and gives the pressure
//     of the wall particles that do not (NeumannWalls.hpp). A new treatment is one new
//     class and one line in types().
//
// Usage (system/mpsSchemes)
//     wallBoundary  neumann;   // neumann | neumannLayers | dummyParticles

#include "core/ParticleFields.hpp"
#include "core/Selector.hpp"
#include "core/Types.hpp"
#include "numerics/Mask.hpp"
#include "numerics/pressure/PressurePoisson.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace mps::numerics {

struct WallTreatmentSetup {
    scalar l0 = 0;
    // The projection form of the Neumann condition (pressureEquation divergenceSource yes).
    bool projectionForm = false;
};

class WallTreatment {
public:
    using Constructor = Factory<WallTreatment, const WallTreatmentSetup&>;
    static const Selector<Constructor::Function>& types();

    virtual ~WallTreatment() = default;

    // Recomputes the masks for these particle types (particles may have been removed).
    void updateMasks(std::span<const label> types);
    Mask fluid() const { return fluid_; }
    // Neighbours in the operators and in the Laplacian rows of the pressure equation.
    Mask interacting() const { return interacting_; }
    Mask numberDensity() const { return numberDensity_; }
    Mask surfaceCandidates() const { return surfaceCandidates_; }
    // The particles that cover the circles of the covered-circle test.
    Mask cover() const { return cover_; }
    // Neighbours in div u*: not the walls whose pressure jump carries their share of the
    // projection.
    Mask divergenceNeighbours() const { return divergenceNeighbours_; }
    // The particles with a row of their own in the pressure equation (when off the free
    // surface): each takes the equation's whole source, div u* included.
    Mask solvers() const { return solvers_; }

    // Whether a particle of this type solves the Poisson equation (when off the free surface).
    bool solvesPressure(label type) const { return rules_.solvesPressure[static_cast<std::size_t>(type)]; }
    // Whether every particle's pressure is an unknown of its own, which keeps the matrix
    // symmetric (conjugate gradients and Cholesky need it).
    bool symmetricMatrix() const;

    // Sets partnerOf and wallJump of the particles that take their pressure from a fluid
    // partner (the Neumann walls); `system` holds the unknowns, partnerOf is -1 and
    // wallJump 0 everywhere on entry.
    virtual void setWallPressures(const PressureEquationInput&, PressureSystem&) {}

protected:
    // Each rule by particle type: fluid, wall, dummy.
    struct Rules {
        std::array<bool, 3> interacts;
        std::array<bool, 3> countsInNumberDensity;
        std::array<bool, 3> mayBeOnSurface;
        std::array<bool, 3> covers;
        std::array<bool, 3> solvesPressure;
        std::array<bool, 3> takesPartnerPressure;
    };
    explicit WallTreatment(const Rules& rules) : rules_(rules) {}

    bool takesPartnerPressure(label type) const
    {
        return rules_.takesPartnerPressure[static_cast<std::size_t>(type)];
    }

private:
    Rules rules_;
    std::vector<std::uint8_t> fluid_, interacting_, numberDensity_, surfaceCandidates_, cover_,
        divergenceNeighbours_, solvers_;
};

} // namespace mps::numerics
