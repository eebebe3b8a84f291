#include "numerics/bodies/RigidBodyDynamics.hpp"

#include "core/Error.hpp"
#include "core/VectorText.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

namespace mps::numerics {

namespace {

// The rotation by |v| about v / |v|.
Eigen::Quaterniond rotationBy(const Vector& rotationVector)
{
    const scalar angle = rotationVector.norm();
    if (angle == 0) {
        return Eigen::Quaterniond::Identity();
    }
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotationVector / angle));
}

void zeroFixed(Vector& v, const std::array<bool, 3>& fixed)
{
    for (int axis = 0; axis < 3; ++axis) {
        if (fixed[axis]) {
            v[axis] = 0;
        }
    }
}

// A body that may turn needs a positive moment of inertia about every axis it may turn
// about: z in 2D, all three in 3D.
void checkInertia(const Eigen::Matrix3d& inertia, int dimension)
{
    if (dimension == 2) {
        if (!(inertia(2, 2) > 0)) {
            throw Error("rigid body: the moment of inertia about z must be positive, not " +
                        std::to_string(inertia(2, 2)) + " kg m^2");
        }
        return;
    }
    const Vector moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();  // ascending
    if (!(moments[0] > 1e-12 * moments[2])) {
        throw Error("rigid body: the inertia is singular or not positive (principal moments " + vectorText(moments) +
                    " kg m^2); a body that may rotate needs a positive moment about every axis");
    }
}

} // namespace

RigidBodyDynamics::RigidBodyDynamics(const MassProperties& body, int dimension, const RigidBodyConstraints& constraints)
    : body_(body), dimension_(dimension), constraints_(constraints)
{
    if (dimension != 2 && dimension != 3) {
        throw Error("rigid body: the dimension must be 2 or 3, not " + std::to_string(dimension));
    }
    if (!(body.mass > 0)) {
        throw Error("rigid body: the mass must be positive, not " + std::to_string(body.mass) + " kg");
    }
    if (dimension == 2) {
        constraints_.fixedTranslation[2] = true;
    }
    if (!constraints_.fixedRotation) {
        checkInertia(body.inertia, dimension);
    }
}

Eigen::Matrix3d RigidBodyDynamics::worldInertia(const Eigen::Quaterniond& orientation) const
{
    const Eigen::Matrix3d R = orientation.toRotationMatrix();
    return R * body_.inertia * R.transpose();
}

// Solved with the very matrix the next step multiplies w by to get L back: with the
// inverse of the reference inertia instead, the angular momentum of a torque-free body
// drifts by round-off every step.
Vector RigidBodyDynamics::angularVelocity(const Eigen::Quaterniond& orientation, const Vector& angularMomentum) const
{
    if (dimension_ == 2) {
        return Vector(0, 0, angularMomentum.z() / body_.inertia(2, 2));
    }
    return worldInertia(orientation).llt().solve(angularMomentum);
}

void RigidBodyDynamics::advance(RigidBodyState& state, const Vector& force, const Vector& moment, scalar dt) const
{
    const Vector velocity = state.velocity;
    state.velocity += dt / body_.mass * force;
    zeroFixed(state.velocity, constraints_.fixedTranslation);
    state.centre += dt * state.velocity;
    state.acceleration = (state.velocity - velocity) / dt;
    zeroFixed(state.acceleration, constraints_.fixedTranslation);
    advanceRotation(state, moment, dt);
}

void RigidBodyDynamics::advanceRotation(RigidBodyState& state, const Vector& moment, scalar dt) const
{
    if (constraints_.fixedRotation) {
        state.angularVelocity.setZero();
        state.angularAcceleration.setZero();
        return;
    }
    const Vector turning = dimension_ == 2 ? Vector(0, 0, moment.z()) : moment;
    const Vector angularMomentum = worldInertia(state.orientation) * state.angularVelocity + dt * turning;
    const Vector startVelocity = angularVelocity(state.orientation, angularMomentum);
    state.orientation = (rotationBy(dt * startVelocity) * state.orientation).normalized();

    const Vector previous = state.angularVelocity;
    state.angularVelocity = angularVelocity(state.orientation, angularMomentum);
    state.angularAcceleration = (state.angularVelocity - previous) / dt;
}

Vector RigidBodyDynamics::position(const RigidBodyState& state, const Vector& referenceCentre,
                                   const Vector& referencePoint) const
{
    return state.centre + state.orientation * (referencePoint - referenceCentre);
}

Vector RigidBodyDynamics::pointVelocity(const RigidBodyState& state, const Vector& x) const
{
    return state.velocity + state.angularVelocity.cross(x - state.centre);
}

Vector RigidBodyDynamics::pointAcceleration(const RigidBodyState& state, const Vector& x) const
{
    const Vector r = x - state.centre;
    const Vector& w = state.angularVelocity;
    return state.acceleration + state.angularAcceleration.cross(r) + w.cross(w.cross(r));
}

scalar RigidBodyDynamics::kineticEnergy(const RigidBodyState& state) const
{
    const Vector& w = state.angularVelocity;
    return 0.5 * body_.mass * state.velocity.squaredNorm() + 0.5 * w.dot(worldInertia(state.orientation) * w);
}

void writeState(const RigidBodyState& state, Dictionary& dict)
{
    const Eigen::Quaterniond& q = state.orientation;
    dict.set<Vector>("centre", state.centre);
    dict.set<Vector>("velocity", state.velocity);
    dict.set<std::vector<scalar>>("orientation", {q.w(), q.x(), q.y(), q.z()});
    dict.set<Vector>("angularVelocity", state.angularVelocity);
    dict.set<Vector>("acceleration", state.acceleration);
    dict.set<Vector>("angularAcceleration", state.angularAcceleration);
}

RigidBodyState readState(const Dictionary& dict)
{
    RigidBodyState state;
    state.centre = dict.get<Vector>("centre");
    state.velocity = dict.get<Vector>("velocity");
    const auto q = dict.get<std::vector<scalar>>("orientation");
    if (q.size() != 4) {
        throw dict.error("orientation", "expected the 4 numbers (w x y z) of a unit quaternion, found " +
                                            std::to_string(q.size()));
    }
    // Not normalised here: a restart must continue from the very same numbers.
    state.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    if (std::abs(state.orientation.norm() - 1) > 1e-9) {
        throw dict.error("orientation", "the quaternion (w x y z) must have unit length, not " +
                                            std::to_string(state.orientation.norm()));
    }
    state.angularVelocity = dict.get<Vector>("angularVelocity");
    state.acceleration = dict.get<Vector>("acceleration");
    state.angularAcceleration = dict.get<Vector>("angularAcceleration");
    return state;
}

} // namespace mps::numerics
