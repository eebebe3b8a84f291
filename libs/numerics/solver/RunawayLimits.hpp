#pragma once
// Description
//     When a run has blown up although every value is still finite. A fluid particle
//     faster than `maxSpeed` is removed and counted like one that leaves the domain (a
//     single particle shot out of a splash is not a failed run); more than
//     `maxLostFraction` of the fluid particles lost since the run began is fatal at the
//     step where it happens, so a diverging run (too large a time step, say) stops with a
//     report instead of writing time folders of particles flying off at thousands of m/s.
//     maxSpeed defaults to 10 sqrt(2 |g| h) + 10 max|U_0|, h the domain's extent along g and
//     U_0 the velocities the run first started from: ten times the fastest a particle can
//     fall or be launched; without a body force and at rest there is no default speed
//     limit. The default is kept in each time folder's uniform/time (defaultMaxSpeed, 0
//     for no limit), so a restart applies the uninterrupted run's limit.
//
// Usage (system/mpsSolution)
//     runaway { maxSpeed 40; maxLostFraction 0.1; }   // both optional

#include "core/Dictionary.hpp"
#include "core/Types.hpp"

#include <limits>

namespace mps::numerics {

struct RunawayLimits {
    scalar maxSpeed = std::numeric_limits<scalar>::infinity();  // m/s
    scalar maxLostFraction = 0.1;

    // `defaultMaxSpeed` applies unless the dictionary sets one.
    static RunawayLimits read(const Dictionary& mpsSolution, scalar defaultMaxSpeed);
};

// 10 sqrt(2 |f| h) + 10 maxStartSpeed, or infinity when both are zero.
scalar defaultMaxSpeed(const Vector& bodyForce, const Vector& domainExtent, scalar maxStartSpeed);

} // namespace mps::numerics
