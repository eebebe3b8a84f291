#pragma once
// Description
//     Particle shifting of the paper, after each step, on fluid particles only:
//         dr_i = sum_{j: r_ij <= r0} (r0 - r_ij)/2 * (r_i - r_j)/r_ij
//     with r0 = 0.99 l0 by default. Wall particles count as j and do not move; dummies
//     take no part. All shifts are computed from the positions at the start of the stage
//     and applied together; velocities and pressures are not remapped (the shifts are a
//     small fraction of l0).
//
// Usage
//     constant/mpsModels:  models (gravity shifting);  shiftingCoeffs { r0 0.99; }  // l0

#include "mps/models/ModelTable.hpp"

namespace mps {

class Shifting final : public Model {
public:
    explicit Shifting(const ModelSetup& setup);

    std::string name() const override { return "shifting"; }
    std::vector<Stage> stages() const override { return {Stage::shifting}; }
    void shift(StepContext& context) override;

private:
    scalar r0_;
    std::vector<Vector> change_;
};

} // namespace mps
