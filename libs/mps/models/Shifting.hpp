#pragma once
// Description
//     Particle shifting of the paper, after each step, on fluid particles only:
//         dr_i = sum_{j: r_ij <= r0} (r0 - r_ij)/2 * (r_i - r_j)/r_ij
//     with r0 = 0.99 l0 by default. Wall particles count as j and do not move; dummies
//     take no part. All shifts are computed from the positions at the start of the stage
//     and applied together; pressures are not remapped (the shifts are a small fraction
//     of l0).
//
//     correctVelocity (default no, the paper's) adds dr_i/dt to the velocity, so that the
//     velocity stays the rate at which the particle moves. Without it a particle whose
//     pressure force does not balance gravity (the top rows of still water: the one-sided
//     gradient carries the top row at about 75% of rho g and pushes the second row at about
//     120%) is held in place by the shifts while its velocity keeps growing, about
//     0.9 m/s^2 in the test tank, until the rows tear apart. With it the still tank stays
//     ten times quieter over 1 s, but the coarse dam-break surge arrives late
//     (t sqrt(g/H) = 3.5 instead of 2.2 to 2.7), hence not the default; see docs/solver.md.
//
// Usage
//     constant/mpsModels:  models (gravity shifting);
//                          shiftingCoeffs { r0 0.99; correctVelocity no; }  // r0 in l0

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
    bool correctVelocity_;
    std::vector<Vector> change_;
};

} // namespace mps
