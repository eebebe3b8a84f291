#pragma once
// Description
//     A tank moving with displacement X(t), simulated in the tank's frame: the walls stay
//     at rest and the fluid feels the equivalent body force -d2X/dt2 (the paper's
//     sloshing set-up). The motion is a prescribed motion (bodies/PrescribedMotion.hpp),
//     sinusoidal or replayed from a table, without rotation (a rotating frame would add
//     forces this model does not have). The same dictionary moves the tank's walls
//     instead when given to a rigid body (RigidBodies.hpp).
//
// Usage (constant/mpsModels)
//     models (gravity frameAcceleration);
//     frameAccelerationCoeffs { motion sinusoidal; amplitude (0.05 0 0); omega 4.8332; }
//     // or
//     frameAccelerationCoeffs { motion table; file "motion.dat"; direction (1 0 0); }
//     // motion.dat (relative to constant/): lines "t X" or "t Xx Xy [Xz]", '#' comments

#include "numerics/models/ModelTable.hpp"

#include "numerics/bodies/PrescribedMotion.hpp"

#include <memory>

namespace mps::numerics {

class FrameAcceleration final : public Model {
public:
    explicit FrameAcceleration(const ModelSetup& setup);

    std::string name() const override { return "frameAcceleration"; }
    std::vector<Stage> stages() const override { return {Stage::bodyForce}; }
    Vector bodyForce(scalar time) const override;

    // The tank's acceleration d2X/dt2 at `time`.
    Vector acceleration(scalar time) const;

private:
    std::unique_ptr<PrescribedMotion> motion_;
};

} // namespace mps::numerics
