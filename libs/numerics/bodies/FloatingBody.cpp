#include "numerics/bodies/FloatingBody.hpp"

#include "core/Error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

namespace mps::numerics {

FloatingBody::FloatingBody(const Dictionary& dict, int dimension, scalar l0) : dimension_(dimension), l0_(l0)
{
    dict.checkKeywords({"motion", "mass", "density", "centreOfMass", "inertia", "fixedTranslation",
                        "fixedRotation", "addedMassCoefficient"});
    addedMassCoefficient_ = dict.getOrDefault<scalar>("addedMassCoefficient", 1);
    if (!(addedMassCoefficient_ >= 0)) {
        throw dict.error("addedMassCoefficient", "the added-mass coefficient must not be negative");
    }
    if (dict.found("mass") == dict.found("density")) {
        throw dict.error("motion", "a floating body needs either its mass (kg) or its density (kg/m^3)");
    }
    if (dict.found("mass")) {
        mass_ = dict.get<scalar>("mass");
        if (!(*mass_ > 0)) {
            throw dict.error("mass", "the mass must be positive");
        }
    } else {
        density_ = dict.get<scalar>("density");
        if (!(*density_ > 0)) {
            throw dict.error("density", "the density must be positive");
        }
    }
    if (dict.found("centreOfMass")) {
        centreOfMass_ = dict.get<Vector>("centreOfMass");
    }
    if (dict.found("inertia")) {
        // OpenFOAM's symmTensor order: xx xy xz yy yz zz.
        const auto components = dict.get<std::vector<scalar>>("inertia");
        if (components.size() != 6) {
            throw dict.error("inertia", "expected the inertia about the centre of mass as 6 numbers "
                                        "(xx xy xz yy yz zz, kg m^2), not " + std::to_string(components.size()));
        }
        Eigen::Matrix3d inertia;
        inertia << components[0], components[1], components[2], components[1], components[3], components[4],
            components[2], components[4], components[5];
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(inertia);
        if (!(principal.eigenvalues().minCoeff() >= 0)) {
            throw dict.error("inertia", "an inertia tensor has no negative principal moment");
        }
        inertia_ = inertia;
    }
    for (const auto& axis : dict.getOrDefault<std::vector<std::string>>("fixedTranslation", {})) {
        if (axis != "x" && axis != "y" && axis != "z") {
            throw dict.error("fixedTranslation", "expected axes x, y or z, not '" + axis + "'");
        }
        constraints_.fixedTranslation[static_cast<std::size_t>(axis[0] - 'x')] = true;
    }
    constraints_.fixedRotation = dict.getOrDefault<bool>("fixedRotation", false);
}

void FloatingBody::setReference(std::span<const Vector> reference)
{
    const scalar cell = std::pow(l0_, dimension_);
    const auto count = static_cast<scalar>(reference.size());
    const scalar particleMass = mass_ ? *mass_ / count : *density_ * cell;
    MassProperties body = massProperties(reference, particleMass, l0_, dimension_);
    if (centreOfMass_) {
        // The inertia about the given centre, by the parallel-axis theorem.
        const Vector d = *centreOfMass_ - body.centreOfMass;
        body.inertia += body.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
        body.centreOfMass = *centreOfMass_;
    }
    if (inertia_) {
        body.inertia = *inertia_;
    }
    referenceCentre_ = body.centreOfMass;
    volume_ = count * cell;
    dynamics_.emplace(body, dimension_, constraints_);
    if (!restored_) {
        state_ = RigidBodyState{};
        state_.centre = referenceCentre_;
    }
}

scalar FloatingBody::mass() const { return dynamics_ ? dynamics_->massProperties().mass : 0; }

RigidBodyState FloatingBody::predicted(scalar dt) const
{
    RigidBodyState next = state_;
    next.centre += dt * state_.velocity;
    const scalar angle = dt * state_.angularVelocity.norm();
    if (angle > 0) {
        next.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, state_.angularVelocity.normalized())) *
                           state_.orientation;
        next.orientation.normalize();
    }
    return next;
}

void FloatingBody::advance(const Vector& fluidForce, const Vector& fluidMoment, const Vector& bodyForce, scalar rho,
                           scalar dt)
{
    // With the stabilising mass m_s: (m + m_s) a^(n+1) = F + m f + m_s a^n, the inertia
    // scaled alike; the dynamics divide by m, so the force and moment passed are scaled by
    // m / (m + m_s).
    const scalar m = mass();
    const scalar ms = addedMassCoefficient_ * rho * volume_;
    const Eigen::Matrix3d inertia = dynamics_->worldInertia(state_.orientation);
    const Vector force = (m * (fluidForce + m * bodyForce) + ms * m * state_.acceleration) / (m + ms);
    const Vector moment = (m * fluidMoment + ms * inertia * state_.angularAcceleration) / (m + ms);
    dynamics_->advance(state_, force, moment, dt);
}

Vector FloatingBody::position(const RigidBodyState& state, const Vector& reference) const
{
    return dynamics_->position(state, referenceCentre_, reference);
}

Vector FloatingBody::velocityAt(const RigidBodyState& state, const Vector& x) const
{
    return dynamics_->pointVelocity(state, x);
}

Vector FloatingBody::accelerationAt(const RigidBodyState& state, const Vector& x) const
{
    return dynamics_->pointAcceleration(state, x);
}

void FloatingBody::writeState(Dictionary& dict) const
{
    numerics::writeState(state_, dict);
}

void FloatingBody::readState(const Dictionary& dict)
{
    state_ = numerics::readState(dict);
    restored_ = true;
}

} // namespace mps::numerics
