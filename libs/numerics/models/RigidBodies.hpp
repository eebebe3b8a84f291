#pragma once
// Description
//     Walls that move: each body is one or more wall shapes of constant/lattice (their
//     wall and dummy particles, as mpsGenerate made them) moving rigidly by a prescribed
//     motion (bodies/PrescribedMotion.hpp). Before the fluid's prediction the body's
//     particles are placed where the motion has them at the end of the step, with its
//     velocity there, so the pressure equation sees the wall where it will be (its
//     number density, div u* and the Neumann condition's relative velocity); the
//     acceleration of each wall particle enters the Neumann wall pressure (the paper's
//     Eq. 4 term), the velocity the viscous term and the collisions.
//
//     Each particle is placed from its reference position, the vector field `position0`
//     (zero for particles of no body): at the first start it is the generated position
//     taken back through the motion at the start time, and it is written with every time
//     folder, so a restart places the walls exactly as the uninterrupted run.
//
// Usage (constant/mpsModels)
//     models (gravity rigidBodies);
//     rigidBodiesCoeffs
//     {
//         piston
//         {
//             shapes      (piston);       // shapes of constant/lattice, walls only
//             motion      sinusoidal;     // sinusoidal | table (PrescribedMotion.hpp)
//             amplitude   (0.05 0 0);
//             omega       6.28;
//             rampTime    1;
//         }
//     }

#include "numerics/bodies/PrescribedMotion.hpp"
#include "numerics/models/ModelTable.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mps::numerics {

class RigidBodies final : public Model {
public:
    explicit RigidBodies(const ModelSetup& setup);

    std::string name() const override { return "rigidBodies"; }
    std::vector<Stage> stages() const override { return {Stage::motion}; }
    void move(StepContext& context, std::span<Vector> wallAcceleration) override;

private:
    struct Body {
        std::string name;
        std::unique_ptr<PrescribedMotion> motion;
    };

    // Registers position0 where the start's time folder has none.
    void setReferencePositions(ParticleFields& particles, scalar startTime) const;
    // The body a particle belongs to, or -1.
    int bodyOf(label type, label shape) const;

    std::vector<Body> bodies_;
    std::vector<int> bodyOfShape_;  // by the particles' shape index
    std::vector<std::string> shapeNames_;
    bool referenceChecked_ = false;
};

} // namespace mps::numerics
