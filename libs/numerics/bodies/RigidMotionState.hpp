#pragma once
// Description
//     Where a rigid body is at one time and how it moves, relative to its reference
//     configuration (the particles as generated): a point X of the reference is at
//         x = c + d + R (X - c)
//     with c the rotation's origin, d the displacement and R the rotation; it moves at
//         u = v + w x r,   a = dv/dt + dw/dt x r + w x (w x r),   r = x - (c + d).
//     A prescribed motion (PrescribedMotion.hpp) gives one of these for any time; every
//     particle of a body is placed from its reference position, so the body stays rigid to
//     round-off however many steps it takes.

#include "core/Types.hpp"

#include <Eigen/Geometry>

namespace mps::numerics {

struct RigidMotionState {
    Vector origin = Vector::Zero();        // c, fixed in the reference configuration
    Vector displacement = Vector::Zero();  // d
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R
    Vector velocity = Vector::Zero();             // v = dd/dt
    Vector acceleration = Vector::Zero();         // dv/dt
    Vector angularVelocity = Vector::Zero();      // w
    Vector angularAcceleration = Vector::Zero();  // dw/dt

    Vector position(const Vector& reference) const { return origin + displacement + rotation * (reference - origin); }
    // The reference point now at x (the inverse of position()).
    Vector reference(const Vector& x) const
    {
        return origin + rotation.transpose() * (x - origin - displacement);
    }
    Vector velocityAt(const Vector& x) const { return velocity + angularVelocity.cross(x - origin - displacement); }
    Vector accelerationAt(const Vector& x) const
    {
        const Vector r = x - origin - displacement;
        return acceleration + angularAcceleration.cross(r) + angularVelocity.cross(angularVelocity.cross(r));
    }
};

} // namespace mps::numerics
