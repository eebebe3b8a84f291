#include "numerics/bodies/SinusoidalMotion.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace mps::numerics {

SinusoidalMotion::SinusoidalMotion(const Dictionary& dict, int dimension)
{
    dict.checkKeywords({"motion", "amplitude", "angleAmplitude", "axis", "origin", "omega", "phase", "rampTime"});
    amplitude_ = dict.getOrDefault<Vector>("amplitude", Vector::Zero());
    angleAmplitude_ = dict.getOrDefault<scalar>("angleAmplitude", 0) * std::numbers::pi / 180;
    if (amplitude_.isZero() && angleAmplitude_ == 0) {
        throw dict.error("motion", "a sinusoidal motion needs an amplitude (m) or an angleAmplitude (degrees)");
    }
    if (dimension == 2 && amplitude_.z() != 0) {
        throw dict.error("amplitude", "a 2D motion stays in the x-y plane: the amplitude's z must be 0");
    }
    axis_ = rotationAxis(dict, dimension);
    origin_ = dict.getOrDefault<Vector>("origin", Vector::Zero());
    omega_ = dict.get<scalar>("omega");
    if (!(omega_ > 0)) {
        throw dict.error("omega", "omega (rad/s) must be positive");
    }
    phase_ = dict.getOrDefault<scalar>("phase", 0);
    rampTime_ = dict.getOrDefault<scalar>("rampTime", 0);
    if (!(rampTime_ >= 0)) {
        throw dict.error("rampTime", "rampTime (s) must not be negative");
    }
}

RigidMotionState SinusoidalMotion::at(scalar time) const
{
    // f = r s with s = sin(omega t + phase); the ramp r and its derivatives.
    scalar r = 1, dr = 0, ddr = 0;
    if (time < rampTime_) {
        const scalar k = std::numbers::pi / rampTime_;
        r = 0.5 * (1 - std::cos(k * time));
        dr = 0.5 * k * std::sin(k * time);
        ddr = 0.5 * k * k * std::cos(k * time);
    }
    const scalar s = std::sin(omega_ * time + phase_);
    const scalar c = std::cos(omega_ * time + phase_);
    const scalar f = r * s;
    const scalar df = dr * s + r * omega_ * c;
    const scalar ddf = ddr * s + 2 * dr * omega_ * c - r * omega_ * omega_ * s;

    RigidMotionState state;
    state.origin = origin_;
    state.displacement = f * amplitude_;
    state.velocity = df * amplitude_;
    state.acceleration = ddf * amplitude_;
    if (angleAmplitude_ != 0) {
        state.rotation = Eigen::AngleAxisd(angleAmplitude_ * f, axis_).toRotationMatrix();
        state.angularVelocity = angleAmplitude_ * df * axis_;
        state.angularAcceleration = angleAmplitude_ * ddf * axis_;
    }
    return state;
}

} // namespace mps::numerics
