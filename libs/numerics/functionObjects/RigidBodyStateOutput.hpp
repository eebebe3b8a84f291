#pragma once
// Description
//     The state of each rigid body of the rigidBodies model (models/RigidBodies.hpp), one
//     row each time its writeControl asks (every step by default), in
//     postProcessing/<name>/<startTime>/<body>.dat:
//       time  centre (x y z)  rotation (x y z)  velocity (x y z)  angularVelocity (x y z)
//       force (x y z)  moment (x y z)
//     centre: a floating body's centre of mass, or a prescribed motion's origin moved with
//     it; rotation: the rotation vector from the reference configuration, axis times angle
//     in degrees (in 2D (0 0 angle)); force and moment: the fluid's pressure on the body,
//     plus its viscous stress when laminarViscosity runs (N, N m; per metre of span in 2D)
//     about that centre, at the step's pressure solve.
//     Every row is flushed.
//
// Usage (system/controlDict)
//     functions
//     {
//         bodies
//         {
//             type            rigidBodyState;
//             writeControl    timeStep;
//             writeInterval   1;
//         }
//     }

#include "numerics/functionObjects/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <vector>

namespace mps::numerics {

class RigidBodyStateOutput final : public FunctionObject {
public:
    explicit RigidBodyStateOutput(const FunctionObjectSetup& setup);

    void sample(const ParticleState& state) override;

private:
    std::vector<std::unique_ptr<std::ofstream>> files_;  // by the model's body index
};

} // namespace mps::numerics
