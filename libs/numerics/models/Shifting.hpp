#pragma once
// Description
//     Particle shifting of the paper, after each step, on fluid particles only:
//         dr_i = sum_{j: r_ij <= r0} (r0 - r_ij)/2 * (r_i - r_j)/r_ij
//     with r0 = 0.99 l0 by default. Wall particles count as j and do not move; dummies
//     take no part. All shifts are computed from the positions at the start of the stage
//     and applied together; pressures are not remapped (the shifts are a small fraction
//     of l0).
//
//     velocity: what the shift does to the velocity.
//       unchanged     (the paper's) nothing.
//       displacement  u_i += dr_i/dt, so that the velocity stays the rate at which the
//                     particle moves. Without it a particle whose pressure force does not
//                     balance gravity is held in place by the shifts while its velocity
//                     keeps growing until the rows tear apart; but a pair found deep inside
//                     each other's r0 is thrown apart at (r0 - r)/dt, which turns the
//                     squeeze of an impact into a rebound (energy gains at impacts) and
//                     pushes the film arriving at a wall away from it (late impacts).
//       approach      (default) every pair closer than r0 that is closing loses its
//                     approach speed, at most (r0 - r)/dt: two fluid particles along their
//                     line of centres, half each; a fluid particle at a wall across the
//                     wall's surface (its normal, numerics/walls/WallNormals.hpp), once
//                     however many wall particles are within r0, so that the water slides
//                     along walls; at a corner or edge, where no normal is known, along each
//                     line of centres. The shift's pairs stop closing in, momentum is kept,
//                     and no kinetic energy is added (an inelastic contact, never a push).
//                     See docs/solver.md.
//
// Usage
//     constant/mpsModels:  models (gravity shifting);
//                          shiftingCoeffs { r0 0.99; velocity approach; }  // r0 in l0

#include "numerics/models/ModelTable.hpp"

#include <cstdint>
#include <vector>

namespace mps::numerics {

enum class ShiftVelocity { unchanged, displacement, approach };

class Shifting final : public Model {
public:
    explicit Shifting(const ModelSetup& setup);

    std::string name() const override { return "shifting"; }
    std::vector<Stage> stages() const override { return {Stage::shifting}; }
    void shift(StepContext& context) override;

private:
    scalar r0_;
    ShiftVelocity velocity_;
    std::vector<Vector> shift_, velocityChange_, normals_;
    std::vector<std::uint8_t> fluid_;  // the threads share the fluid particles (balancedRange)
};

} // namespace mps::numerics
