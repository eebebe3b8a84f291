#include "numerics/models/FrameAcceleration.hpp"

namespace mps::numerics {

FrameAcceleration::FrameAcceleration(const ModelSetup& setup)
    : motion_(PrescribedMotion::New(setup.coeffs, setup.simulationCase, setup.kernel.dimension))
{
    if (motion_->rotates()) {
        throw setup.coeffs.error("motion", "frameAcceleration moves the frame without rotating it; give the "
                                           "rotation to the tank's walls as a rigid body instead");
    }
}

Vector FrameAcceleration::acceleration(scalar time) const
{
    return motion_->at(time).acceleration;
}

Vector FrameAcceleration::bodyForce(scalar time) const
{
    return -acceleration(time);
}

} // namespace mps::numerics
