#pragma once
// Description
//     An optional physical or numerical effect, listed by name in constant/mpsModels and
//     joining the stages of the time step it declares (cf. LAMMPS fixes):
//       collision   on velocities before the step (StepContext at r^n)
//       bodyForce   a uniform acceleration added in the prediction and seen by the
//                   Neumann wall condition (gravity, frame acceleration)
//       explicit    per-particle accelerations added in the prediction (viscosity)
//       shifting    on fluid positions after the correction
//       motion      places moving walls' particles before the prediction, with their
//                   velocities and accelerations, and after the correction those the
//                   fluid moves (rigid bodies)
//     A model that is not listed is never constructed, so it costs nothing.
//
// Usage (constant/mpsModels)
//     models (gravity shifting collision);
//     shiftingCoeffs { r0 0.99; }

#include "core/Dictionary.hpp"
#include "core/ParticleFields.hpp"
#include "core/Types.hpp"
#include "numerics/StepContext.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mps::numerics {

enum class Stage { collision, bodyForce, explicitForces, shifting, motion };

const char* name(Stage stage);

class Model {
public:
    virtual ~Model() = default;

    virtual std::string name() const = 0;
    virtual std::vector<Stage> stages() const = 0;

    // Stage::collision: changes velocities of fluid particles.
    virtual void collide(StepContext&) {}
    // Stage::bodyForce: the uniform acceleration at `time`.
    virtual Vector bodyForce(scalar /*time*/) const { return Vector::Zero(); }
    // Stage::explicitForces: adds to the acceleration of each fluid particle.
    virtual void addAcceleration(StepContext&, std::span<Vector> /*acceleration*/) {}
    // Stage::shifting: moves fluid particles.
    virtual void shift(StepContext&) {}
    // Stage::motion: moves wall particles to where they are at context.time + deltaT, sets
    // their velocities there and their accelerations in `wallAcceleration`.
    virtual void move(StepContext&, std::span<Vector> /*wallAcceleration*/) {}
    // Stage::motion, after the correction: bodies moved by the fluid take the force of the
    // pressure just solved and the body force f, and move to the end of the step.
    virtual void respond(StepContext&, const Vector& /*bodyForce*/, std::span<const Vector> /*wallAcceleration*/) {}

    // What a restart needs beyond the particle fields, in the sub-dictionary of the
    // model's name in uniform/time.
    virtual void writeState(Dictionary&) const {}
    virtual void readState(const Dictionary&) {}
};

} // namespace mps::numerics
