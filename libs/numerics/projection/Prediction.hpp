#pragma once
// Description
//     The explicit half of the projection (stage "prediction"), on the fluid particles
//     (`fluid`, the wall treatment's mask):
//         u* = u^n + dt (f + a_i),    r* = r^n + dt u*
//     with f the uniform body force of the bodyForce models and a_i the accelerations of
//     the explicit models (e.g. viscosity). Walls and dummies do not move. r^n of every
//     particle goes to `startPositions` (the correction starts from it), copied in the same
//     loop so that each thread reads the positions it is about to update.

#include "core/ParticleFields.hpp"
#include "numerics/Mask.hpp"

#include <span>

namespace mps::numerics {

void predict(ParticleFields& particles, Mask fluid, scalar deltaT, const Vector& bodyForce,
             std::span<const Vector> acceleration, std::span<Vector> startPositions);

} // namespace mps::numerics
