#include "numerics/functionObjects/RigidBodyStateOutput.hpp"

#include "numerics/models/RigidBodies.hpp"

#include <filesystem>
#include <numbers>

namespace mps::numerics {

RigidBodyStateOutput::RigidBodyStateOutput(const FunctionObjectSetup& setup) : FunctionObject(setup)
{
    setup.dict.checkKeywords(commonKeywords());
    const auto bodies = RigidBodies::declaredBodies(setup.simulationCase);
    if (bodies.empty()) {
        throw setup.dict.error("type", "rigidBodyState writes the bodies of the rigidBodies model, which "
                                       "constant/mpsModels does not list");
    }
    const auto folder = setup.outputFolder();
    std::filesystem::create_directories(folder);
    for (const auto& body : bodies) {
        const auto file = folder / (body + ".dat");
        files_.push_back(std::make_unique<std::ofstream>(file));
        std::ofstream& out = *files_.back();
        if (!out) {
            throw Error("cannot write " + file.string());
        }
        out.precision(setup.writePrecision);
        out << "# Rigid body " << body << ": rotation in degrees (axis times angle), force and moment "
            << "of the fluid's pressure about the centre\n"
            << "# Time centre_x centre_y centre_z rotation_x rotation_y rotation_z U_x U_y U_z omega_x omega_y "
               "omega_z force_x force_y force_z moment_x moment_y moment_z\n";
    }
}

void RigidBodyStateOutput::sample(const ParticleState& state)
{
    const RigidBodies* model = RigidBodies::of(state.solver ? state.solver->models : nullptr);
    if (!model) {
        return;  // over written time folders the bodies' forces are not known
    }
    for (std::size_t b = 0; b < files_.size(); ++b) {
        const RigidBodies::Pose pose = model->pose(b, state.time);
        const auto& body = model->bodies()[b];
        std::ofstream& out = *files_[b];
        out << state.time;
        for (const Vector& v : {pose.centre, Vector(pose.rotation * 180 / std::numbers::pi), pose.velocity,
                                pose.angularVelocity, body.force, body.moment}) {
            out << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
        }
        out << std::endl;
    }
}

} // namespace mps::numerics
