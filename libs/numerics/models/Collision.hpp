#pragma once
// Description
//     Collision handling of the paper (after Koh, Gao & Luo 2012), before each step: a
//     pair predicted to come closer than rmin within the step loses its approach speed.
//     For fluid particle i and neighbour j (fluid or wall) with e_ij = (r_j - r_i)/r_ij and
//     normal relative speed v_n = (u_j - u_i).e_ij:
//         if v_n < 0 and r_ij + v_n dt <= rmin:   du_i += eps v_n e_ij
//     eps = 0.5 against a fluid particle (both change, momentum is kept, the relative
//     normal speed becomes zero) and 1.0 against a wall particle (the wall is unaffected).
//     The paper calls this relative velocity "tangential"; it is the component along the
//     line of centres that brings two particles together, so that is the one removed
//     (the tangential one cannot close the gap). Corrections are computed from the
//     velocities at the start of the stage and then applied together.
//
//     rmin is 0.85 l0 by default, the distance of the standard MPS collision (Koshizuka's,
//     and PolyMPS's): the corrected gradient exerts no repulsion between two particles in
//     a uniform pressure, so a pair closing below the lattice spacing is stopped only
//     here. At the paper's 0.3 l0 (etc/caseDicts/paper) nothing stops it before it is
//     nearly on top of the other, and without shifting still water breaks up within a
//     second (docs/solver.md, "The default method").
//
// Usage
//     constant/mpsModels:  models (gravity collision);  collisionCoeffs { rmin 0.85; }  // l0

#include "numerics/models/ModelTable.hpp"

namespace mps::numerics {

class Collision final : public Model {
public:
    explicit Collision(const ModelSetup& setup);

    std::string name() const override { return "collision"; }
    std::vector<Stage> stages() const override { return {Stage::collision}; }
    void collide(StepContext& context) override;

private:
    scalar rmin_;
    std::vector<Vector> change_;
};

} // namespace mps::numerics
