#pragma once
// Description
//     Walls that move: each body is one or more wall shapes of constant/lattice (their
//     wall and dummy particles, as mpsGenerate made them) moving rigidly, either by a
//     prescribed motion (bodies/PrescribedMotion.hpp: `motion sinusoidal | table`) or
//     floating, moved by the fluid (bodies/FloatingBody.hpp: `motion floating`).
//
//     Before the fluid's prediction a body's particles are placed where the step ends (a
//     prescribed motion) or where its velocity takes them (a floating body), with their
//     velocities, so the pressure equation sees the wall where it will be (its number
//     density, div u* and the Neumann condition's relative velocity); the acceleration of
//     each wall particle enters the Neumann wall pressure (the paper's Eq. 4 term), the
//     velocity the viscous term and the collisions. After the correction a floating body
//     takes the fluid's force (its pressure, and with laminarViscosity the viscous term's
//     reaction on the body's wall particles) and moves to the end of the step. The force of every body
//     is kept for output (functionObjects/RigidBodyStateOutput.hpp); the pressure on a moving
//     wall's faces as on a floating body's (FloatingBody.hpp).
//
//     Each particle is placed from its reference position, the vector field `position0`
//     (zero for particles of no body): at the first start it is the generated position
//     taken back through the motion at the start time, and it is written with every time
//     folder, so a restart places the walls exactly as the uninterrupted run. A floating
//     body's state (centre, orientation, velocities, accelerations, the fluid's force) is
//     kept in uniform/time under `rigidBodies`.
//
// Usage (constant/mpsModels)
//     models (gravity rigidBodies);
//     rigidBodiesCoeffs
//     {
//         piston
//         {
//             shapes      (piston);       // shapes of constant/lattice, walls only
//             motion      sinusoidal;     // sinusoidal | table | floating
//             amplitude   (0.05 0 0);
//             omega       6.28;
//             rampTime    1;
//         }
//         box { shapes (box); motion floating; density 500; }
//     }

#include "core/CaseLattice.hpp"
#include "numerics/bodies/FloatingBody.hpp"
#include "numerics/bodies/PrescribedMotion.hpp"
#include "numerics/models/ModelTable.hpp"

#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

namespace mps::numerics {

class RigidBodies final : public Model {
public:
    explicit RigidBodies(const ModelSetup& setup);

    std::string name() const override { return "rigidBodies"; }
    std::vector<Stage> stages() const override { return {Stage::motion}; }
    void move(StepContext& context, std::span<Vector> wallAcceleration) override;
    void respond(StepContext& context, const Vector& bodyForce, std::span<const Vector> wallAcceleration) override;
    void writeState(Dictionary& dict) const override;
    void readState(const Dictionary& dict) override;

    struct Body {
        std::string name;
        std::unique_ptr<PrescribedMotion> motion;  // or
        std::optional<FloatingBody> floating;
        // The lattice cells of its particles (reference configuration), for its surface.
        std::unordered_set<std::int64_t> cells;
        // The fluid's force and moment (about the centre) of the last step: pressure, and
        // viscous stress when laminarViscosity runs.
        Vector force = Vector::Zero();
        Vector moment = Vector::Zero();
    };
    const std::vector<Body>& bodies() const { return bodies_; }

    // The particle fields the bodies use: each particle's shape (as mpsGenerate writes it),
    // its reference position (written with every time folder), and the viscous force of the
    // fluid on each wall particle when laminarViscosity runs (LaminarViscosity.hpp), which
    // the bodies add to the pressure's force.
    static inline const std::string shapeField = "shape";
    static inline const std::string referenceField = "position0";
    static inline const std::string viscousForceField = "wallViscousForce";
    // Where body b is at `time` (at the end of the last step for a floating body): the
    // centre (of mass, or the prescribed motion's origin moved), the rotation vector from
    // the reference configuration (rad), the velocity of that centre and the angular velocity.
    struct Pose {
        Vector centre, rotation, velocity, angularVelocity;
    };
    Pose pose(std::size_t b, scalar time) const;
    // Where the point of body b's reference configuration is at `time` (a floating body:
    // at the end of the last step); the index of the body named so, or -1.
    Vector place(std::size_t b, const Vector& reference, scalar time) const;
    int find(const std::string& bodyName) const;

    // The run's rigidBodies model, or null (no such model, or no run: over time folders).
    static const RigidBodies* of(const ModelTable* models);
    // The bodies constant/mpsModels declares, in order (the model's body indices); empty
    // unless its models list rigidBodies. For those that set up before the model exists.
    static std::vector<std::string> declaredBodies(const Case& simulationCase);

private:
    // Registers position0 where the start's time folder has none, and sets up the
    // floating bodies from their reference particles.
    void setReferencePositions(const StepContext& context);
    // Calls visit(i, b, position0_i, x_i, u_i) for every particle i of a body b.
    template <class Visit> void forEachBodyParticle(ParticleFields& particles, Visit visit) const;
    // The body a particle belongs to, or -1.
    int bodyOf(label type, label shape) const;
    std::int64_t cellKey(const Vector& reference, const Eigen::Vector3i& offset) const;
    // The fluid's pressure force and moment (about `centre`) on a body turned by `rotation`
    // from its reference configuration.
    void pressureForce(const Body& body, const Vector& centre, const Eigen::Matrix3d& rotation,
                       const StepContext& context, const Vector& bodyForce,
                       std::span<const Vector> wallAcceleration, Vector& force, Vector& moment) const;
    // Adds the viscous force of the fluid on the body's wall particles, and its moment.
    void addViscousForce(const Body& body, const Vector& centre, const StepContext& context, Vector& force,
                         Vector& moment) const;

    CaseLattice lattice_;
    std::vector<Body> bodies_;
    std::vector<int> bodyOfShape_;  // by the particles' shape index
    bool referenceChecked_ = false;
};

} // namespace mps::numerics
