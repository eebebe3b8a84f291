// The rigid body of a floating wall shape: mass properties of lattice particles against the
// continuous body's, the step against exact solutions of a constant force and moment, the
// torque-free asymmetric body, the 2D restriction, constraints, point kinematics and the
// state's restart.

#include "numerics/bodies/FloatingBody.hpp"
#include "numerics/bodies/MassProperties.hpp"
#include "numerics/bodies/RigidBodyDynamics.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <unistd.h>
#include <vector>

using namespace mps;
using namespace mps::numerics;
using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;

namespace {

// cells[0] x cells[1] x cells[2] particles at the centres of lattice cells of side l0 from
// `corner`; cells[2] = 1 and z = 0 in 2D.
std::vector<Vector> boxLattice(const std::array<int, 3>& cells, scalar l0, const Vector& corner, int dimension)
{
    std::vector<Vector> x;
    for (int k = 0; k < cells[2]; ++k) {
        for (int j = 0; j < cells[1]; ++j) {
            for (int i = 0; i < cells[0]; ++i) {
                x.push_back(corner + l0 * Vector(i + 0.5, j + 0.5, dimension == 3 ? k + 0.5 : 0));
            }
        }
    }
    return x;
}

// A solid box (side z = 0: a plate in the x-y plane) of uniform density.
MassProperties continuousBox(scalar mass, const Vector& corner, const Vector& sides)
{
    const Vector s2 = sides.cwiseProduct(sides);
    return {mass, corner + sides / 2, (mass / 12 * Vector(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y())).asDiagonal()};
}

// The parallel-axis theorem: two bodies as one.
MassProperties combined(const MassProperties& a, const MassProperties& b)
{
    MassProperties sum{a.mass + b.mass, (a.mass * a.centreOfMass + b.mass * b.centreOfMass) / (a.mass + b.mass),
                       a.inertia + b.inertia};
    for (const MassProperties* part : {&a, &b}) {
        const Vector d = part->centreOfMass - sum.centreOfMass;
        sum.inertia += part->mass * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
    }
    return sum;
}

void requireSame(const MassProperties& actual, const MassProperties& expected)
{
    CHECK(actual.mass == Approx(expected.mass).epsilon(1e-13));
    CHECK((actual.centreOfMass - expected.centreOfMass).norm() <= 1e-13 * expected.centreOfMass.norm());
    INFO("inertia\n" << actual.inertia << "\nexpected\n" << expected.inertia);
    CHECK((actual.inertia - expected.inertia).norm() <= 1e-12 * expected.inertia.norm());
}

// The angle of a rotation about `axis` (unit), in (-2 pi, 2 pi).
scalar angleAbout(const Quaterniond& q, const Vector& axis)
{
    return 2 * std::atan2(q.vec().dot(axis), q.w());
}

// The angle between two directions.
scalar angleBetween(const Vector& a, const Vector& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

// An asymmetric body: principal moments 1, 2, 3 kg m^2 along the columns of `axes`.
const Matrix3d principalAxes = AngleAxisd(0.7, Vector(1, 2, 3).normalized()).toRotationMatrix();
const MassProperties asymmetricBody{2.0, Vector(0.1, 0.2, 0.3),
                                    principalAxes * Vector(1, 2, 3).asDiagonal() * principalAxes.transpose()};

} // namespace

TEST_CASE("lattice particles have the mass, centre and inertia of the continuous box", "[rigidBody]")
{
    const scalar l0 = 0.01;
    const scalar rho = 1000;
    const Vector corner(0.3, -0.2, 0.1);

    SECTION("2D rectangle")
    {
        const auto x = boxLattice({7, 4, 1}, l0, Vector(corner.x(), corner.y(), 0), 2);
        const scalar mass = rho * 7 * 4 * l0 * l0;
        requireSame(massProperties(x, rho * l0 * l0, l0, 2),
                    continuousBox(mass, Vector(corner.x(), corner.y(), 0), Vector(7 * l0, 4 * l0, 0)));
    }
    SECTION("3D box")
    {
        const auto x = boxLattice({5, 3, 4}, l0, corner, 3);
        const scalar mass = rho * 5 * 3 * 4 * std::pow(l0, 3);
        requireSame(massProperties(x, rho * std::pow(l0, 3), l0, 3),
                    continuousBox(mass, corner, Vector(5 * l0, 3 * l0, 4 * l0)));
    }
    SECTION("3D L-shape: the parallel-axis sum of its two boxes")
    {
        const scalar m = rho * std::pow(l0, 3);
        auto x = boxLattice({6, 2, 3}, l0, corner, 3);
        const auto upright = boxLattice({2, 4, 3}, l0, corner + Vector(0, 2 * l0, 0), 3);
        x.insert(x.end(), upright.begin(), upright.end());
        const MassProperties expected =
            combined(continuousBox(36 * m, corner, l0 * Vector(6, 2, 3)),
                     continuousBox(24 * m, corner + Vector(0, 2 * l0, 0), l0 * Vector(2, 4, 3)));
        REQUIRE(std::abs(expected.inertia(0, 1)) > 0.1 * expected.inertia(0, 0));  // a product of inertia to get right
        requireSame(massProperties(x, m, l0, 3), expected);
    }
}

TEST_CASE("a constant force: the centre's path is first order in dt, its velocity exact", "[rigidBody]")
{
    const MassProperties body = continuousBox(3.0, Vector::Zero(), Vector(0.2, 0.3, 0.4));
    const RigidBodyDynamics dynamics(body, 3, {});
    const Vector x0(0.5, 1.0, -0.2), v0(0.1, 0.2, -0.3), force(2.0, -29.43, 1.5);
    const scalar endTime = 1.0;

    const auto centreError = [&](int steps) {
        RigidBodyState state{x0, v0};
        for (int n = 0; n < steps; ++n) {
            dynamics.advance(state, force, Vector::Zero(), endTime / steps);
        }
        const Vector exactVelocity = v0 + endTime / body.mass * force;
        CHECK((state.velocity - exactVelocity).norm() <= 1e-13 * exactVelocity.norm());
        CHECK((state.acceleration - force / body.mass).norm() <= 1e-9 * force.norm() / body.mass);
        CHECK(state.orientation.coeffs() == Quaterniond::Identity().coeffs());
        const Vector exactCentre = x0 + endTime * v0 + endTime * endTime / (2 * body.mass) * force;
        return (state.centre - exactCentre).norm();
    };
    const scalar coarse = centreError(100);
    const scalar fine = centreError(200);
    CHECK(coarse > 0);
    CHECK(coarse / fine == Approx(2).epsilon(0.1));
}

TEST_CASE("a constant moment about a principal axis: omega exact, the angle first order in dt", "[rigidBody]")
{
    const int dimension = GENERATE(2, 3);
    INFO("dimension " << dimension);
    const Vector axis = dimension == 2 ? Vector::UnitZ() : Vector::UnitY();
    const MassProperties body = continuousBox(3.0, Vector::Zero(), Vector(0.2, 0.3, dimension == 2 ? 0 : 0.4));
    const scalar inertia = axis.dot(body.inertia * axis);
    const RigidBodyDynamics dynamics(body, dimension, {});
    const scalar moment = 0.02;
    const scalar endTime = 1.0;  // turns by about 0.5 rad

    const auto angleError = [&](int steps) {
        RigidBodyState state;
        for (int n = 0; n < steps; ++n) {
            dynamics.advance(state, Vector::Zero(), moment * axis, endTime / steps);
        }
        const Vector exactOmega = moment * endTime / inertia * axis;
        CHECK((state.angularVelocity - exactOmega).norm() <= 1e-13 * exactOmega.norm());
        CHECK(state.orientation.vec().cross(axis).norm() <= 1e-15);
        return std::abs(angleAbout(state.orientation, axis) - moment * endTime * endTime / (2 * inertia));
    };
    const scalar coarse = angleError(100);
    const scalar fine = angleError(200);
    CHECK(coarse > 0);
    CHECK(coarse / fine == Approx(2).epsilon(0.1));
}

TEST_CASE("torque-free asymmetric body: angular momentum kept, energy drift as derived, rotation orthonormal",
          "[rigidBody]")
{
    const RigidBodyDynamics dynamics(asymmetricBody, 3, {});
    RigidBodyState state;
    state.orientation = Quaterniond(AngleAxisd(0.4, Vector(-1, 0.5, 2).normalized()));
    state.angularVelocity = Vector(0.5, -1.0, 0.8);
    const Matrix3d& I = asymmetricBody.inertia;
    const auto worldInertia = [&](const RigidBodyState& s) {
        const Matrix3d R = s.orientation.toRotationMatrix();
        return Matrix3d(R * I * R.transpose());
    };
    const Vector momentum = worldInertia(state) * state.angularVelocity;
    const scalar energy = dynamics.kineticEnergy(state);

    // Each step turns the body by dt w about w = I_w^-1 L, so the body-frame momentum turns
    // by -dt w: E' - E = dt^2/2 (w x L) . I_w^-1 (w x L) + O(dt^3) >= 0. Summed over the steps
    // the predicted growth must match the actual one to O(dt) relative.
    const scalar dt = 1e-3;
    scalar predictedGrowth = 0;
    scalar momentumError = 0;
    scalar orthonormalityError = 0;
    scalar omegaTurned = 0;
    const Vector omega0 = state.angularVelocity;
    for (int n = 0; n < 20000; ++n) {
        const Vector wxL = state.angularVelocity.cross(momentum);
        predictedGrowth += dt * dt / 2 * wxL.dot(worldInertia(state).inverse() * wxL);
        dynamics.advance(state, Vector::Zero(), Vector::Zero(), dt);
        momentumError = std::max(momentumError, (worldInertia(state) * state.angularVelocity - momentum).norm());
        const Matrix3d R = state.orientation.toRotationMatrix();
        orthonormalityError = std::max(orthonormalityError, (R * R.transpose() - Matrix3d::Identity()).norm());
        omegaTurned = std::max(omegaTurned, angleBetween(state.angularVelocity, omega0));
    }
    INFO("momentum error " << momentumError << " of " << momentum.norm() << ", orthonormality " << orthonormalityError);
    CHECK(momentumError <= 1e-12 * momentum.norm());
    CHECK(orthonormalityError <= 1e-14);
    CHECK(omegaTurned > 0.5);  // w is not constant: the body tumbles
    const scalar growth = dynamics.kineticEnergy(state) - energy;
    INFO("energy " << energy << " grew by " << growth << ", predicted " << predictedGrowth);
    CHECK(predictedGrowth < 0.05 * energy);
    CHECK(growth == Approx(predictedGrowth).epsilon(0.01));
}

TEST_CASE("spin about the largest principal axis stays about it, about the middle one it does not", "[rigidBody]")
{
    const RigidBodyDynamics dynamics(asymmetricBody, 3, {});
    const Vector perturbation = principalAxes.col(0);

    const auto largestDeparture = [&](const Vector& spinAxis) {
        RigidBodyState state;
        state.orientation = Quaterniond(AngleAxisd(0.4, Vector(-1, 0.5, 2).normalized()));
        const scalar spin = 2 * std::numbers::pi;
        state.angularVelocity = state.orientation * (spin * spinAxis + 0.01 * spin * perturbation);
        scalar departure = 0;
        for (int n = 0; n < 20000; ++n) {  // 20 turns
            dynamics.advance(state, Vector::Zero(), Vector::Zero(), 1e-3);
            departure = std::max(departure, angleBetween(state.angularVelocity, state.orientation * spinAxis));
        }
        return departure;
    };
    CHECK(largestDeparture(principalAxes.col(2)) < 0.05);
    CHECK(largestDeparture(principalAxes.col(1)) > 0.5);
}

TEST_CASE("2D: out-of-plane force and moments change nothing", "[rigidBody]")
{
    const scalar l0 = 0.01;
    const auto x = boxLattice({6, 3, 1}, l0, Vector(0.1, 0.2, 0), 2);
    const RigidBodyDynamics dynamics(massProperties(x, 1000 * l0 * l0, l0, 2), 2, {});
    RigidBodyState planar;
    planar.velocity = Vector(0.1, -0.2, 0);
    planar.orientation = Quaterniond(AngleAxisd(0.3, Vector::UnitZ()));
    planar.angularVelocity = Vector(0, 0, 0.5);
    RigidBodyState pushed = planar;
    for (int n = 0; n < 100; ++n) {
        dynamics.advance(planar, Vector(1, -2, 0), Vector(0, 0, 0.007), 1e-3);
        dynamics.advance(pushed, Vector(1, -2, 5), Vector(3, -4, 0.007), 1e-3);
    }
    CHECK(pushed.centre == planar.centre);
    CHECK(pushed.velocity == planar.velocity);
    CHECK(pushed.orientation.coeffs() == planar.orientation.coeffs());
    CHECK(pushed.angularVelocity == planar.angularVelocity);
    CHECK(pushed.centre.z() == 0);
    CHECK(pushed.velocity.z() == 0);
    CHECK(pushed.acceleration.z() == 0);
    CHECK(pushed.orientation.x() == 0);
    CHECK(pushed.orientation.y() == 0);
    CHECK(pushed.angularVelocity.head<2>().isZero(0));
    CHECK(pushed.angularAcceleration.head<2>().isZero(0));
    CHECK(angleAbout(pushed.orientation, Vector::UnitZ()) > 0.3);
}

TEST_CASE("constraints: a fixed direction and fixed rotation", "[rigidBody]")
{
    const MassProperties body = continuousBox(3.0, Vector::Zero(), Vector(0.2, 0.3, 0.4));
    RigidBodyState start;
    start.centre = Vector(0.5, 1.0, -0.2);
    start.velocity = Vector(0.1, 0.3, -0.1);
    start.orientation = Quaterniond(AngleAxisd(0.4, Vector(-1, 0.5, 2).normalized()));
    start.angularVelocity = Vector(0.5, -1.0, 0.8);
    const Vector force(2.0, -29.43, 1.5), moment(0.1, 0.2, -0.3);

    SECTION("fixed y translation")
    {
        RigidBodyConstraints constraints;
        constraints.fixedTranslation[1] = true;
        const RigidBodyDynamics dynamics(body, 3, constraints);
        RigidBodyState state = start;
        for (int n = 0; n < 100; ++n) {
            dynamics.advance(state, force, moment, 1e-3);
        }
        CHECK(state.centre.y() == start.centre.y());
        CHECK(state.velocity.y() == 0);
        CHECK(state.acceleration.y() == 0);
        CHECK(state.velocity.x() == Approx(start.velocity.x() + 0.1 * force.x() / body.mass));
        CHECK(state.velocity.z() == Approx(start.velocity.z() + 0.1 * force.z() / body.mass));
        CHECK(angleBetween(state.orientation * Vector::UnitX(), start.orientation * Vector::UnitX()) > 0.01);
    }
    SECTION("fixed rotation")
    {
        RigidBodyConstraints constraints;
        constraints.fixedRotation = true;
        const RigidBodyDynamics dynamics(body, 3, constraints);
        RigidBodyState state = start;
        for (int n = 0; n < 100; ++n) {
            dynamics.advance(state, force, moment, 1e-3);
        }
        CHECK(state.orientation.coeffs() == start.orientation.coeffs());
        CHECK(state.angularVelocity == Vector::Zero());
        CHECK(state.angularAcceleration == Vector::Zero());
        CHECK(state.velocity.y() == Approx(start.velocity.y() + 0.1 * force.y() / body.mass));
    }
}

TEST_CASE("point velocity and acceleration are the derivatives of the point's position", "[rigidBody]")
{
    const RigidBodyDynamics dynamics(asymmetricBody, 3, {});
    const Vector referenceCentre = asymmetricBody.centreOfMass;
    const Vector referencePoint(0.6, -0.3, 0.5);
    const Quaterniond referenceTurn(AngleAxisd(0.4, Vector(-1, 0.5, 2).normalized()));
    const Vector axis = Vector(0.3, -0.5, 1).normalized();

    // Centre c0 + v0 t + a t^2/2, turning about a fixed axis by theta0 + w0 t + alpha t^2/2.
    const Vector c0(0.5, 1.0, -0.2), v0(0.4, -0.3, 0.2), a(1.0, -2.0, 0.5);
    const scalar theta0 = 0.2, w0 = 2.0, alpha = -1.5;
    const auto stateAt = [&](scalar t) {
        RigidBodyState s;
        s.centre = c0 + t * v0 + t * t / 2 * a;
        s.velocity = v0 + t * a;
        s.acceleration = a;
        s.orientation = Quaterniond(AngleAxisd(theta0 + w0 * t + alpha * t * t / 2, axis)) * referenceTurn;
        s.angularVelocity = (w0 + alpha * t) * axis;
        s.angularAcceleration = alpha * axis;
        return s;
    };
    const auto x = [&](scalar t) { return dynamics.position(stateAt(t), referenceCentre, referencePoint); };

    const scalar t = 0.3, h = 1e-3;
    const Vector velocity = (x(t + h) - x(t - h)) / (2 * h);
    const Vector acceleration = (x(t + h) - 2 * x(t) + x(t - h)) / (h * h);
    CHECK((dynamics.pointVelocity(stateAt(t), x(t)) - velocity).norm() <= 1e-5);
    CHECK((dynamics.pointAcceleration(stateAt(t), x(t)) - acceleration).norm() <= 1e-5);
    CHECK(acceleration.norm() > 1);
}

TEST_CASE("a written and re-read state is exactly the same and continues bit for bit", "[rigidBody]")
{
    const RigidBodyDynamics dynamics(asymmetricBody, 3, {});
    RigidBodyState state;
    state.centre = Vector(1.0 / 3, -0.1, 2.0 / 7);
    state.velocity = Vector(0.1, std::sqrt(2.0), -1e-17);
    state.orientation = Quaterniond(AngleAxisd(0.4, Vector(-1, 0.5, 2).normalized()));
    state.angularVelocity = Vector(0.5, -1.0, 0.8);
    const Vector force(0.3, -19.62, 0.1), moment(0.01, -0.02, 0.03);
    for (int n = 0; n < 7; ++n) {
        dynamics.advance(state, force, moment, 1e-3);
    }

    const auto folder = std::filesystem::temp_directory_path() / ("mpsTestRigidBody-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    Dictionary written("body");
    writeState(state, written);
    written.writeFile(folder / "body", "dictionary", "body");
    RigidBodyState reread = readState(Dictionary::readFile(folder / "body"));
    std::filesystem::remove_all(folder);

    const auto requireIdentical = [](const RigidBodyState& a, const RigidBodyState& b) {
        CHECK(a.centre == b.centre);
        CHECK(a.velocity == b.velocity);
        CHECK(a.orientation.coeffs() == b.orientation.coeffs());
        CHECK(a.angularVelocity == b.angularVelocity);
        CHECK(a.acceleration == b.acceleration);
        CHECK(a.angularAcceleration == b.angularAcceleration);
    };
    requireIdentical(reread, state);
    dynamics.advance(state, force, moment, 1e-3);
    dynamics.advance(reread, force, moment, 1e-3);
    requireIdentical(reread, state);

    written.set<std::vector<scalar>>("orientation", {1, 0, 0});
    CHECK_THROWS_WITH(readState(written), Catch::Contains("orientation") && Catch::Contains("4 numbers"));
    written.set<std::vector<scalar>>("orientation", {1, 0, 0, 0.1});
    CHECK_THROWS_WITH(readState(written), Catch::Contains("unit length"));
}

TEST_CASE("a body without mass or with a singular inertia it could turn about is an error", "[rigidBody]")
{
    MassProperties body = continuousBox(3.0, Vector::Zero(), Vector(0.2, 0.3, 0.4));
    const MassProperties massless{0.0, body.centreOfMass, body.inertia};
    CHECK_THROWS_WITH(RigidBodyDynamics(massless, 3, {}), Catch::Contains("mass must be positive"));
    CHECK_THROWS_WITH(RigidBodyDynamics(massless, 2, {}), Catch::Contains("mass must be positive"));

    body.inertia(0, 0) = 0;  // a thin rod along x
    CHECK_THROWS_WITH(RigidBodyDynamics(body, 3, {}), Catch::Contains("inertia is singular"));
    CHECK_NOTHROW(RigidBodyDynamics(body, 2, {}));  // turns about z only
    body.inertia(2, 2) = 0;
    CHECK_THROWS_WITH(RigidBodyDynamics(body, 2, {}), Catch::Contains("moment of inertia about z"));
    RigidBodyConstraints noRotation;
    noRotation.fixedRotation = true;
    CHECK_NOTHROW(RigidBodyDynamics(body, 3, noRotation));
    CHECK_THROWS_WITH(massProperties(std::vector<Vector>{}, 1.0, 0.01, 3), Catch::Contains("without particles"));
}

TEST_CASE("a floating body turns with the inertia it is given, else with its particles'", "[rigidBody]")
{
    // Four particles of a 2D box, 1 kg; a moment of 2 N m about z for one step of 0.01 s,
    // with no stabilising mass: omega = M dt / I.
    const std::vector<Vector> reference{Vector(0, 0, 0), Vector(0.01, 0, 0), Vector(0, 0.01, 0),
                                        Vector(0.01, 0.01, 0)};
    const auto omegaAfterOneStep = [&](const std::string& extra) {
        FloatingBody body(Dictionary::parse("motion floating; mass 1; addedMassCoefficient 0; " + extra, "box"), 2,
                          0.01);
        body.setReference(reference);
        body.advance(Vector::Zero(), Vector(0, 0, 2), Vector::Zero(), 1000, 0.01);
        return body.state().angularVelocity.z();
    };
    CHECK(omegaAfterOneStep("inertia (0 0 0 0 0 0.5);") == Approx(2 * 0.01 / 0.5).epsilon(1e-12));
    // The particles' own: four cells of side l0 about their centre, m (l0^2 / 6 + l0^2 / 2).
    const scalar own = 1.0 * (0.01 * 0.01 / 6 + 0.01 * 0.01 / 2);
    CHECK(omegaAfterOneStep("") == Approx(2 * 0.01 / own).epsilon(1e-9));
}
