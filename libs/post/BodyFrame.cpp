#include "post/BodyFrame.hpp"

#include "numerics/models/RigidBodies.hpp"

namespace mps::post {

BodyFrame::BodyFrame(const Dictionary& dict, const Case& simulationCase)
{
    if (!dict.found("frame")) {
        return;
    }
    body_ = dict.get<std::string>("frame");
    const Dictionary models = simulationCase.readConstant("mpsModels");
    const Dictionary* bodies = models.findDict("rigidBodiesCoeffs");
    if (!bodies || !bodies->isDict(*body_)) {
        throw dict.error("frame", "no body '" + *body_ + "' in constant/mpsModels' rigidBodiesCoeffs");
    }
    outsideSolver_ = dict.error("frame", "locations in the frame of body '" + *body_ +
                                             "' are sampled inside mpsSolve only, where the body's motion is known");
}

std::vector<Vector> BodyFrame::place(const std::vector<Vector>& reference, const numerics::ParticleState& state) const
{
    if (!body_) {
        return reference;
    }
    const numerics::RigidBodies* model = nullptr;
    if (state.solver && state.solver->models) {
        for (const auto& m : state.solver->models->models()) {
            model = model ? model : dynamic_cast<const numerics::RigidBodies*>(m.get());
        }
    }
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
