#include "post/BodyFrame.hpp"

#include "core/CaseLattice.hpp"
#include "numerics/models/RigidBodies.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace mps::post {

BodyFrame::BodyFrame(const Dictionary& dict, const Case& simulationCase)
{
    if (!dict.found("frame")) {
        return;
    }
    body_ = dict.get<std::string>("frame");
    const auto bodies = numerics::RigidBodies::declaredBodies(simulationCase);
    if (std::find(bodies.begin(), bodies.end(), *body_) == bodies.end()) {
        throw dict.error("frame", "no body '" + *body_ + "' of the rigidBodies model in constant/mpsModels");
    }
    const CaseLattice lattice = CaseLattice::read(simulationCase);
    dimension_ = lattice.dimension;
    const Dictionary models = simulationCase.readConstant("mpsModels");
    for (const auto& shape : models.subDict("rigidBodiesCoeffs").subDict(*body_).get<std::vector<std::string>>("shapes")) {
        const auto found = std::find(lattice.shapes.begin(), lattice.shapes.end(), shape);
        if (found != lattice.shapes.end()) {
            shapes_.push_back(static_cast<label>(found - lattice.shapes.begin()));
        }
    }
    noReference_ = dict.error("frame", "locations in the frame of body '" + *body_ +
                                           "' follow its particles over time folders, and this one has no "
                                           "particles of it with '" + numerics::RigidBodies::referenceField +
                                           "' and '" + numerics::RigidBodies::shapeField +
                                           "' (mpsSolve writes both)");
}

std::vector<Vector> BodyFrame::place(const std::vector<Vector>& reference, const numerics::ParticleState& state) const
{
    if (!body_) {
        return reference;
    }
    const numerics::RigidBodies* model = numerics::RigidBodies::of(state.solver ? state.solver->models : nullptr);
    if (!model) {
        return placeByParticles(reference, state.particles);
    }
    const auto b = static_cast<std::size_t>(model->find(*body_));
    std::vector<Vector> placed;
    for (const Vector& x : reference) {
        placed.push_back(model->place(b, x, state.time));
    }
    return placed;
}

std::vector<Vector> BodyFrame::placeByParticles(const std::vector<Vector>& reference,
                                                const ParticleFields& particles) const
{
    const std::string& referenceField = numerics::RigidBodies::referenceField;
    const std::string& shapeField = numerics::RigidBodies::shapeField;
    if (!particles.has(referenceField) || !particles.has(shapeField)) {
        throw *noReference_;
    }
    const auto& x0 = particles.get<Vector>(referenceField);
    const auto& x = particles.position();
    const auto& shape = particles.get<label>(shapeField);
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (!particles.isFluid(i) && std::find(shapes_.begin(), shapes_.end(), shape[i]) != shapes_.end()) {
            members.push_back(i);
        }
    }
    if (members.empty()) {
        throw *noReference_;
    }
    Vector centre0 = Vector::Zero();
    Vector centre = Vector::Zero();
    for (const std::size_t i : members) {
        centre0 += x0[i];
        centre += x[i];
    }
    centre0 /= static_cast<scalar>(members.size());
    centre /= static_cast<scalar>(members.size());
    // The rotation R minimising sum |R (x0 - centre0) - (x - centre)|^2: in 2D its angle,
    // in 3D from the SVD of the covariance (Kabsch).
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    if (dimension_ == 2) {
        scalar cross = 0;
        scalar dot = 0;
        for (const std::size_t i : members) {
            const Vector a = x0[i] - centre0;
            const Vector b = x[i] - centre;
            cross += a.x() * b.y() - a.y() * b.x();
            dot += a.x() * b.x() + a.y() * b.y();
        }
        rotation = Eigen::AngleAxisd(std::atan2(cross, dot), Vector::UnitZ()).toRotationMatrix();
    } else {
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (const std::size_t i : members) {
            covariance += (x0[i] - centre0) * (x[i] - centre).transpose();
        }
        const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
        flip(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
        rotation = svd.matrixV() * flip * svd.matrixU().transpose();
    }
    std::vector<Vector> placed;
    for (const Vector& location : reference) {
        placed.push_back(rotation * (location - centre0) + centre);
    }
    return placed;
}

} // namespace mps::post
