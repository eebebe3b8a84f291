#pragma once
// Description
//     Sampling locations that move with a rigid body (the rigidBodies model's, by the
//     `frame` keyword of a probes or waveGauges entry): the locations are given where they
//     are in the body's reference configuration (as generated) and follow its motion, as a
//     sensor on a moving tank's wall or a gauge in it does. Without `frame` they stay put.
//
//     Inside mpsSolve the model says where the body is. Over written time folders
//     (mpsProbes) the body's motion is recovered from its own particles: mpsSolve writes
//     each particle's reference position `position0`, and the rotation and translation that
//     take the body's reference particles onto their written positions (a least-squares
//     fit, exact for a rigid body) take the locations along.
//
// Usage (system/controlDict, functions)
//     gauges { type waveGauges; locations ((0.02 0 0) (0.59 0 0)); frame tank; }

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mps::post {

class BodyFrame {
public:
    // Reads `frame`; the body must be one of the rigidBodies model's in constant/mpsModels.
    BodyFrame(const Dictionary& dict, const Case& simulationCase);

    bool moves() const { return body_.has_value(); }
    // The header line that says so, for the sample files.
    std::string note() const { return "Locations in the frame of body " + body_.value_or("") + ", moving with it"; }
    // The locations where the body has taken them in this state.
    std::vector<Vector> place(const std::vector<Vector>& reference, const numerics::ParticleState& state) const;

private:
    // Over time folders: the rigid motion of the body's particles from position0 to position.
    std::vector<Vector> placeByParticles(const std::vector<Vector>& reference, const ParticleFields& particles) const;

    std::optional<std::string> body_;
    int dimension_ = 2;
    std::vector<label> shapes_;  // the body's shape indices (the particles' `shape`)
    std::optional<Error> noReference_;  // at the entry's line, for a time folder without the fields
};

} // namespace mps::post
