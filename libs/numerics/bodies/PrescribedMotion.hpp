#pragma once
// Description
//     A rigid motion given as a function of time (RigidMotionState.hpp), selected by the
//     `motion` keyword of its dictionary:
//       sinusoidal  SinusoidalMotion.hpp: d = A f(t), angle = Theta f(t) about `axis`
//                   through `origin`, f(t) = r(t) sin(omega t + phase), r a ramp
//       table       TabulatedMotion.hpp: displacement and angle replayed from a file of
//                   rows (t ...), with derivatives from a cubic spline
//     The walls of a moving body follow it (models/RigidBodies.hpp), and a moving frame
//     takes its acceleration as a body force (models/FrameAcceleration.hpp): one motion
//     dictionary for both routes.
//
// Usage (a body in constant/mpsModels' rigidBodiesCoeffs, or frameAccelerationCoeffs)
//     motion      sinusoidal;
//     amplitude   (0.05 0 0);  // m
//     omega       4.8332;      // rad/s

#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "numerics/bodies/RigidMotionState.hpp"

#include <memory>

namespace mps::numerics {

class PrescribedMotion {
public:
    virtual ~PrescribedMotion() = default;

    // The motion named by `motion` in `dict`; files are relative to the case's constant/.
    // In 2D the displacement stays in the x-y plane and rotations are about z.
    static std::unique_ptr<PrescribedMotion> New(const Dictionary& dict, const Case& simulationCase, int dimension);

    virtual RigidMotionState at(scalar time) const = 0;
    virtual bool rotates() const = 0;
};

// The rotation axis of `dict` (`axis`, unit length; z when absent), checked for `dimension`.
Vector rotationAxis(const Dictionary& dict, int dimension);

} // namespace mps::numerics
