#pragma once
// Description
//     A wall shape that floats: a rigid body moved by the fluid's pressure and the body
//     force (RigidBodyDynamics.hpp). Its mass is given (`mass`, kg; per metre of span in
//     2D) or follows from a `density` and its particles, each a lattice cell; its centre of
//     mass and inertia come from its particles (MassProperties.hpp) unless `centreOfMass`
//     or `inertia` (about the centre of mass) is given.
//
//     The fluid's force (models/RigidBodies.cpp computes it, for every body) is the pressure
//     integrated over the body's surface (and, with laminarViscosity, the viscous term's
//     reaction on the body's particles), the surface taken as the
//     lattice cell faces of its particles that have no body particle beyond them: a
//     closed surface whose face vectors sum to zero, so a uniform pressure gives no force
//     and a hydrostatic one exactly the weight of the water the cells displace. The
//     pressure on a face is its particle's, carried the half spacing to the face with the
//     gradient of rest rho (f - a_wall), as the Neumann wall condition carries it from the
//     fluid to the wall particle. Only faces with water beyond them count (a fluid
//     neighbour within the number-density radius more than l0/2 out along the face's
//     normal): not a piston's underside on the bed, nor the dry back of a thin wall.
//
//     The fluid's force answers the body's acceleration with the mass of the water that
//     moves with it (its added mass), one step late in this explicit coupling: a body
//     lighter than that added mass then oscillates ever faster and pulls the water under it
//     into tension (the added-mass instability of staggered fluid-structure schemes). So
//     the body moves with a stabilising mass m_s = C rho V beside its own (V the volume of
//     its cells, C `addedMassCoefficient`, 1 unless given), whose force m_s a^n is given
//     back from the last step: (m + m_s) a^(n+1) = F + m f + m_s a^n, its inertia scaled
//     alike. At a steady acceleration the two cancel; the scheme is stable while the true
//     added mass is below m + 2 m_s (a half-density box at the surface: 0.8 rho V). A
//     body with a larger added mass (a thin plate in heave) needs a larger C.
//
//     In a step the body first moves on with its velocity to a predicted pose, where the
//     pressure equation sees it (as the fluid's r* = r^n + dt u*); after the solve it takes
//     the force at that pose and moves from its old pose with the new velocity (as the
//     fluid's r^(n+1) = r^n + dt u^(n+1)). The wall condition of the next step takes the
//     acceleration of this one (the paper's Eq. 4).
//
// Usage (a body in constant/mpsModels' rigidBodiesCoeffs)
//     box
//     {
//         shapes      (box);
//         motion      floating;
//         density     500;            // kg/m^3, or: mass 12.5;
//         centreOfMass (0.5 0.3 0);   // optional
//         inertia (0.1 0 0 0.1 0 0.2);  // optional: xx xy xz yy yz zz about the centre, kg m^2
//         fixedTranslation (x);       // optional: world axes the centre does not move along
//         fixedRotation    no;        // optional
//         addedMassCoefficient 1;     // optional, C of the stabilising mass
//     }

#include "core/Dictionary.hpp"
#include "numerics/bodies/RigidBodyDynamics.hpp"

#include <optional>
#include <span>
#include <string>

namespace mps::numerics {

class FloatingBody {
public:
    FloatingBody(const Dictionary& dict, int dimension, scalar l0);

    // The body's particles as generated (reference configuration), once, at the first step.
    // A state restored from a restart is kept; otherwise the body starts there at rest.
    void setReference(std::span<const Vector> reference);
    bool hasReference() const { return dynamics_.has_value(); }

    const RigidBodyState& state() const { return state_; }
    // Moved on for dt with the current velocities, forces not yet known.
    RigidBodyState predicted(scalar dt) const;
    // One step under the fluid's force and moment (about the centre) and the body force f.
    // rho: the fluid's density, for the stabilising mass.
    void advance(const Vector& fluidForce, const Vector& fluidMoment, const Vector& bodyForce, scalar rho, scalar dt);

    Vector position(const RigidBodyState& state, const Vector& reference) const;
    Vector velocityAt(const RigidBodyState& state, const Vector& x) const;
    Vector accelerationAt(const RigidBodyState& state, const Vector& x) const;

    scalar mass() const;

    void writeState(Dictionary& dict) const;
    void readState(const Dictionary& dict);

private:
    int dimension_;
    scalar l0_;
    std::optional<scalar> mass_, density_;
    std::optional<Vector> centreOfMass_;
    std::optional<Eigen::Matrix3d> inertia_;
    RigidBodyConstraints constraints_;
    scalar addedMassCoefficient_ = 1;
    scalar volume_ = 0;  // of its particles' cells
    std::optional<RigidBodyDynamics> dynamics_;
    Vector referenceCentre_ = Vector::Zero();
    RigidBodyState state_;
    bool restored_ = false;
};

} // namespace mps::numerics
