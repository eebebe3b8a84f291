#pragma once
// Description
//     A sinusoidal rigid motion: displacement d = A f(t) and angle Theta f(t) about `axis`
//     through `origin`, with f(t) = r(t) sin(omega t + phase). The ramp r rises as
//     (1 - cos(pi t / rampTime))/2 over the first rampTime seconds and is 1 after, so a
//     wave maker can start from rest without an impulse (rampTime 0: no ramp). Velocity and
//     acceleration are the exact derivatives.
//
// Usage
//     motion          sinusoidal;
//     amplitude       (0.05 0 0);  // A, m (optional)
//     angleAmplitude  4;           // Theta, degrees (optional; one of the two is needed)
//     axis            (0 0 1);     // of the rotation (z when absent)
//     origin          (0.3 0 0);   // of the rotation ((0 0 0) when absent)
//     omega           4.8332;      // rad/s
//     phase           0;           // rad (optional)
//     rampTime        0;           // s (optional)

#include "numerics/bodies/PrescribedMotion.hpp"

namespace mps::numerics {

class SinusoidalMotion final : public PrescribedMotion {
public:
    SinusoidalMotion(const Dictionary& dict, int dimension);

    RigidMotionState at(scalar time) const override;
    bool rotates() const override { return angleAmplitude_ != 0; }

private:
    Vector amplitude_ = Vector::Zero();
    scalar angleAmplitude_ = 0;  // rad
    Vector axis_ = Vector::UnitZ();
    Vector origin_ = Vector::Zero();
    scalar omega_ = 0;
    scalar phase_ = 0;
    scalar rampTime_ = 0;
};

} // namespace mps::numerics
