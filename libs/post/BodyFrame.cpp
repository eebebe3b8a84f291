#include "post/BodyFrame.hpp"

#include "numerics/models/RigidBodies.hpp"

#include <algorithm>

namespace mps::post {

BodyFrame::BodyFrame(const Dictionary& dict, const Case& simulationCase)
{
    if (!dict.found("frame")) {
        return;
    }
    body_ = dict.get<std::string>("frame");
    const auto bodies = numerics::RigidBodies::declaredBodies(simulationCase);
    if (std::find(bodies.begin(), bodies.end(), *body_) == bodies.end()) {
        throw dict.error("frame", "no body '" + *body_ + "' of the rigidBodies model in constant/mpsModels");
    }
    outsideSolver_ = dict.error("frame", "locations in the frame of body '" + *body_ +
                                             "' are sampled inside mpsSolve only, where the body's motion is known");
}

std::vector<Vector> BodyFrame::place(const std::vector<Vector>& reference, const numerics::ParticleState& state) const
{
    if (!body_) {
        return reference;
    }
    const numerics::RigidBodies* model = numerics::RigidBodies::of(state.solver ? state.solver->models : nullptr);
    if (!model) {
        throw *outsideSolver_;
    }
    const auto b = static_cast<std::size_t>(model->find(*body_));
    std::vector<Vector> placed;
    for (const Vector& x : reference) {
        placed.push_back(model->place(b, x, state.time));
    }
    return placed;
}

} // namespace mps::post
