#pragma once
// Description
//     The motion of a floating rigid body under a force and a moment: 6 degrees of freedom
//     in 3D, 3 in 2D (translation in x-y, rotation about z). One step of length dt takes the
//     symplectic Euler order of the MPS step, velocity first, then position with the new
//     velocity:
//         v^{n+1} = v^n + dt F / m,                  c^{n+1} = c^n + dt v^{n+1}
//         L^{n+1} = I_w(q^n) w^n + dt M,             I_w(q) = R(q) I R(q)^T
//         q^{n+1} = exp(dt I_w(q^n)^-1 L^{n+1}) q^n  (normalised)
//         w^{n+1} = I_w(q^{n+1})^-1 L^{n+1}
//     The angular velocity kept is the one that goes with the new orientation, so that the
//     state's I_w w is the angular momentum: without a moment L stays constant to round-off
//     while w turns with the body, as it does for an asymmetric body. Its kinetic energy
//     then grows by dt^2/2 (w x L).I_w^-1 (w x L) a step, O(dt) over a given time; a body
//     turning about a principal axis, and every body in 2D, keeps it. The accelerations are the last step's velocity changes
//     over dt, which the wall condition of the next step takes (the paper's Eq. 4).
//     Constraints hold translation along world axes or all rotation: those components of
//     velocity and acceleration are zero.
//
// Usage
//     const RigidBodyDynamics body(massProperties(positions, m, l0, dimension), dimension, constraints);
//     body.advance(state, fluidForce + body.massProperties().mass * g, fluidMoment, dt);
//     x = body.position(state, referenceCentre, referencePosition);
//
//     The state in a dictionary (writeState/readState), every scalar written to read back
//     bit for bit; orientation is the unit quaternion (w x y z) from the reference
//     configuration:
//         centre (0.5 0.2 0); velocity (0 -0.1 0); orientation 4(1 0 0 0);
//         angularVelocity (0 0 0.3); acceleration (0 0 0); angularAcceleration (0 0 0);

#include "core/Dictionary.hpp"
#include "numerics/bodies/MassProperties.hpp"

#include <Eigen/Geometry>
#include <array>

namespace mps::numerics {

struct RigidBodyConstraints {
    std::array<bool, 3> fixedTranslation{};  // per world axis x y z: that velocity component stays 0
    bool fixedRotation = false;              // no rotation at all
};

struct RigidBodyState {
    Vector centre = Vector::Zero();                                     // of mass, now (m)
    Vector velocity = Vector::Zero();                                   // of the centre (m/s)
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();    // from the reference configuration
    Vector angularVelocity = Vector::Zero();                            // world frame (rad/s)
    Vector acceleration = Vector::Zero();                               // of the centre over the last step (m/s^2)
    Vector angularAcceleration = Vector::Zero();                        // over the last step (rad/s^2)
};

class RigidBodyDynamics {
public:
    // Throws an Error for a mass that is not positive or an inertia that is singular about
    // a direction the body may rotate in.
    RigidBodyDynamics(const MassProperties& body, int dimension, const RigidBodyConstraints& constraints);

    // One step under the force (N, gravity included) and the moment about the centre
    // (N m), both in the world frame. Components the body cannot follow (out of plane in
    // 2D, constrained ones) are ignored.
    void advance(RigidBodyState& state, const Vector& force, const Vector& moment, scalar dt) const;

    // Where a point given in the reference configuration (whose centre of mass is
    // `referenceCentre`) is now: c + R (X - c0).
    Vector position(const RigidBodyState& state, const Vector& referenceCentre, const Vector& referencePoint) const;
    // Velocity and acceleration of the body's point now at x.
    Vector pointVelocity(const RigidBodyState& state, const Vector& x) const;
    Vector pointAcceleration(const RigidBodyState& state, const Vector& x) const;

    scalar kineticEnergy(const RigidBodyState& state) const;
    const MassProperties& massProperties() const { return body_; }
    // The inertia about the centre in world axes at this orientation, R I R^T.
    Eigen::Matrix3d worldInertia(const Eigen::Quaterniond& orientation) const;

private:
    Vector angularVelocity(const Eigen::Quaterniond& orientation, const Vector& angularMomentum) const;
    void advanceRotation(RigidBodyState& state, const Vector& moment, scalar dt) const;

    MassProperties body_;
    int dimension_;
    RigidBodyConstraints constraints_;
};

void writeState(const RigidBodyState& state, Dictionary& dict);
// Throws an Error at the entry for an orientation that is not 4 numbers of a unit quaternion.
RigidBodyState readState(const Dictionary& dict);

} // namespace mps::numerics
