// Prescribed rigid motions and the walls that follow them: the motions' velocities and
// accelerations against differences of their positions, a table against the function it
// samples, the rigidBodies model's placement of a body's particles, and the input errors.

#include "LatticeHelpers.hpp"
#include "ScratchCase.hpp"

#include "core/Case.hpp"
#include "core/CaseLattice.hpp"
#include "numerics/bodies/CubicSpline.hpp"
#include "numerics/bodies/PrescribedMotion.hpp"
#include "numerics/models/RigidBodies.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mps;
using namespace mps::numerics;

namespace {

const KernelConstants kernel2 = KernelConstants::make(2, 0.01, {2.1, 2.1, 4.0});
const KernelConstants kernel3 = KernelConstants::make(3, 0.01, {2.1, 2.1, 4.0});

// Where a body point X of the reference is at time t.
Vector pointAt(const PrescribedMotion& motion, const Vector& X, scalar t) { return motion.at(t).position(X); }

// Central differences of the point's path against the motion's velocity and acceleration.
void checkDerivatives(const PrescribedMotion& motion, const Vector& X, scalar t, scalar tolerance)
{
    const scalar h = 1e-4;
    const Vector before = pointAt(motion, X, t - h), now = pointAt(motion, X, t), after = pointAt(motion, X, t + h);
    const RigidMotionState state = motion.at(t);
    const Vector velocity = (after - before) / (2 * h);
    const Vector acceleration = (after - 2 * now + before) / (h * h);
    CHECK((state.velocityAt(now) - velocity).norm() <= tolerance * (1 + velocity.norm()));
    CHECK((state.accelerationAt(now) - acceleration).norm() <= 1e3 * tolerance * (1 + acceleration.norm()));
}

} // namespace

TEST_CASE("a sinusoidal motion's velocity and acceleration are the derivatives of its path", "[motion]")
{
    const test::ScratchCase scratch("motionSine");
    const Case simulationCase(scratch.root);
    const Dictionary dict = Dictionary::parse("motion sinusoidal; amplitude (0.05 0.02 0); angleAmplitude 10; "
                                              "origin (0.3 0.1 0); omega 4; phase 0.3; rampTime 1.5;",
                                              "body");
    const auto motion = PrescribedMotion::New(dict, simulationCase, 2);
    CHECK(motion->rotates());
    for (const scalar t : {0.2, 0.9, 1.49, 2.7}) {  // in the ramp and after it
        checkDerivatives(*motion, Vector(0.5, -0.2, 0), t, 1e-6);
    }
    // The ramp starts the motion from rest at its reference pose.
    const RigidMotionState start = motion->at(0);
    CHECK(start.displacement.norm() == 0);
    CHECK(start.velocity.norm() == 0);
    CHECK(start.angularVelocity.norm() == 0);
    CHECK((start.rotation - Eigen::Matrix3d::Identity()).norm() == 0);
    // After the ramp: d = A sin(omega t + phase) exactly.
    CHECK(motion->at(2.0).displacement.x() == Approx(0.05 * std::sin(8.3)).margin(1e-15));
}

TEST_CASE("a cubic spline reproduces a cubic's derivatives between its end intervals", "[motion]")
{
    std::vector<scalar> t, y;
    for (int k = 0; k <= 40; ++k) {
        t.push_back(0.05 * k + 0.01 * std::sin(k));  // uneven spacing
        y.push_back(std::sin(3 * t.back()));
    }
    const CubicSpline spline(t, y);
    for (const scalar s : {0.5, 0.77, 1.3}) {
        CHECK(spline.value(s) == Approx(std::sin(3 * s)).margin(1e-5));
        CHECK(spline.derivative(s) == Approx(3 * std::cos(3 * s)).margin(1e-3));
        CHECK(spline.secondDerivative(s) == Approx(-9 * std::sin(3 * s)).margin(2e-2));
    }
    CHECK(spline.value(-1) == y.front());
    CHECK(spline.value(5) == y.back());
    CHECK(spline.derivative(5) == 0);
}

TEST_CASE("a table replays the sinusoidal motion it samples, rotation included", "[motion]")
{
    const test::ScratchCase scratch("motionTable");
    const scalar amplitude = 0.05, omega = 4, angle = 10;  // degrees
    std::ofstream table(scratch.root / "constant" / "motion.dat");
    table.precision(17);
    table << "# t Xx Xy angle\n";
    for (int k = 0; k <= 2000; ++k) {
        const scalar t = k * 2e-3;
        table << t << ' ' << amplitude * std::sin(omega * t) << " 0 " << angle * std::sin(omega * t) << '\n';
    }
    table.close();
    const Case simulationCase(scratch.root);
    const auto sine = PrescribedMotion::New(
        Dictionary::parse("motion sinusoidal; amplitude (0.05 0 0); angleAmplitude 10; origin (0.2 0 0); omega 4;",
                          "body"),
        simulationCase, 2);
    const auto replay = PrescribedMotion::New(
        Dictionary::parse("motion table; file \"motion.dat\"; axis (0 0 1); origin (0.2 0 0);", "body"),
        simulationCase, 2);
    const Vector X(0.6, 0.3, 0);
    for (const scalar t : {0.3, 1.1, 2.5, 3.7}) {
        const RigidMotionState a = sine->at(t), b = replay->at(t);
        CHECK((b.position(X) - a.position(X)).norm() < 1e-9);
        CHECK((b.velocityAt(b.position(X)) - a.velocityAt(a.position(X))).norm() < 1e-6);
        CHECK((b.accelerationAt(b.position(X)) - a.accelerationAt(a.position(X))).norm() < 1e-3);
    }
    // After the table the body stays at its last pose, at rest.
    const RigidMotionState after = replay->at(10);
    CHECK((after.position(X) - replay->at(4).position(X)).norm() == 0);
    CHECK(after.velocityAt(after.position(X)).norm() == 0);
}

TEST_CASE("motion input errors name the file and line", "[motion][errors]")
{
    const test::ScratchCase scratch("motionErrors");
    const Case simulationCase(scratch.root);
    scratch.write("constant/ragged.dat", "0 0\n0.1 0.01\n0.2 0.02 0.5\n0.3 0.03\n");
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion table; file \"ragged.dat\";", "body"),
                                            simulationCase, 2),
                      Catch::Contains("ragged.dat:3") && Catch::Contains("expected 2 numbers as in the first row"));
    scratch.write("constant/backwards.dat", "0 0\n0.2 0.01\n0.1 0.02\n");
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion table; file \"backwards.dat\";", "body"),
                                            simulationCase, 2),
                      Catch::Contains("backwards.dat:3") && Catch::Contains("must increase"));
    scratch.write("constant/wide.dat", "0 0 0 0\n0.1 0 0 0\n0.2 0 0 0\n");
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion table; file \"wide.dat\";", "body"),
                                            simulationCase, 2),
                      Catch::Contains("wide.dat") && Catch::Contains("found 4 numbers"));
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion table; file \"missing.dat\";", "body"),
                                            simulationCase, 2),
                      Catch::Contains("cannot open the motion table"));
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion sinusoidal;\nangleAmplitude 5;\naxis (1 0 0);\n"
                                                              "omega 1;",
                                                              "body"),
                                            simulationCase, 2),
                      Catch::Contains("body:3") && Catch::Contains("must be (0 0 1)"));
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion sinusoidal; omega 1;", "body"), simulationCase, 2),
                      Catch::Contains("needs an amplitude"));
    CHECK_THROWS_WITH(PrescribedMotion::New(Dictionary::parse("motion swing; omega 1;", "body"), simulationCase, 2),
                      Catch::Contains("unknown motion 'swing'") && Catch::Contains("sinusoidal table"));
}

TEST_CASE("rigidBodies moves a body's wall and dummy particles rigidly and leaves the rest", "[motion][rigidBodies]")
{
    const test::ScratchCase scratch("motionModel");
    CaseLattice lattice;
    lattice.dimension = 3;
    lattice.l0 = 0.01;
    lattice.shapes = {"tank", "paddle", "water"};
    const Case simulationCase(scratch.root);
    lattice.write(simulationCase);
    const Dictionary coeffs = Dictionary::parse(
        "flap { shapes (paddle); motion sinusoidal; amplitude (0.01 0 0.004); angleAmplitude 20; axis (0 1 1); "
        "origin (0.02 0 0); omega 6; }",
        "rigidBodiesCoeffs");
    RigidBodies bodies(ModelSetup{simulationCase, coeffs, kernel3});

    // A 4 x 4 x 4 block: the paddle is the wall and dummy particles of shape 1.
    ParticleFields particles(64);
    particles.position() = test::cubicLattice(4, 0.01);
    auto& shape = particles.add<label>("shape");
    for (std::size_t i = 0; i < 64; ++i) {
        shape[i] = static_cast<label>(i % 3);
        particles.type()[i] = shape[i] == 2 ? 0 : static_cast<label>(1 + i % 2);
    }
    const std::vector<Vector> generated = particles.position();
    const NeighbourList none;
    std::vector<Vector> acceleration(64, Vector::Zero());
    const scalar dt = 1e-3;
    std::vector<Vector> previous = generated;
    for (int step = 0; step < 500; ++step) {
        StepContext context{kernel3, particles, none, step * dt, dt, step, 1000};
        bodies.move(context, acceleration);
        const auto& x = particles.position();
        for (std::size_t i = 0; i < 64; ++i) {
            if (shape[i] != 1) {
                REQUIRE(x[i] == generated[i]);  // tank and water: not the model's
                REQUIRE(acceleration[i].norm() == 0);
                continue;
            }
            // Rigid: every distance within the paddle as generated, to round-off.
            for (std::size_t j = 0; j < 64; ++j) {
                if (shape[j] == 1) {
                    REQUIRE(std::abs((x[i] - x[j]).norm() - (generated[i] - generated[j]).norm()) < 1e-15);
                }
            }
            // The velocity at the step's end against the path's backward difference.
            const Vector u = particles.U()[i];
            REQUIRE((u - (x[i] - previous[i]) / dt).norm() < 2e-3 * (1 + u.norm()));
        }
        previous = x;
    }
    CHECK(particles.has("position0"));
}

TEST_CASE("rigidBodies input errors", "[motion][rigidBodies][errors]")
{
    const test::ScratchCase scratch("motionModelErrors");
    CaseLattice lattice;
    lattice.dimension = 2;
    lattice.l0 = 0.01;
    lattice.shapes = {"tank", "water"};
    const Case simulationCase(scratch.root);
    lattice.write(simulationCase);
    auto make = [&](const std::string& text) {
        RigidBodies(ModelSetup{simulationCase, Dictionary::parse(text, "rigidBodiesCoeffs"), kernel2});
    };
    CHECK_THROWS_WITH(make("piston { shapes (paddle); motion sinusoidal; amplitude (0.1 0 0); omega 1; }"),
                      Catch::Contains("no shape 'paddle' in constant/lattice; its shapes are tank water"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion sinusoidal; amplitude (0.1 0 0); omega 1; }\n"
                           "b { shapes (tank); motion sinusoidal; amplitude (0.1 0 0); omega 1; }"),
                      Catch::Contains("already moves with body 'a'"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion sinusoidal; amplitude (0.1 0 0); omega 1; speed 3; }"),
                      Catch::Contains("speed"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion float; }"),
                      Catch::Contains("unknown body motion 'float'; valid names: floating sinusoidal table"));
    // A floating body needs a mass: given, or from a density.
    CHECK_THROWS_WITH(make("a\n{\n    shapes (tank);\n    motion floating;\n}"),
                      Catch::Contains("rigidBodiesCoeffs:4") && Catch::Contains("either its mass (kg) or its density"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion floating; mass 2; density 500; }"),
                      Catch::Contains("either its mass (kg) or its density"));
    CHECK_THROWS_WITH(make("a\n{\n    shapes (tank);\n    motion floating;\n    density -5;\n}"),
                      Catch::Contains("rigidBodiesCoeffs:5") && Catch::Contains("density must be positive"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion floating; mass 0; }"), Catch::Contains("mass must be positive"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion floating; mass 1; fixedTranslation (x w); }"),
                      Catch::Contains("expected axes x, y or z, not 'w'"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion floating; mass 1; addedMassCoefficient -1; }"),
                      Catch::Contains("must not be negative"));
    CHECK_THROWS_WITH(make("a\n{\n    shapes (tank);\n    motion floating;\n    mass 1;\n    inertia (1 0 0 1 0);\n}"),
                      Catch::Contains("rigidBodiesCoeffs:6") && Catch::Contains("as 6 numbers") &&
                          Catch::Contains("not 5"));
    CHECK_THROWS_WITH(make("a { shapes (tank); motion floating; mass 1; inertia (1 2 0 1 0 1); }"),
                      Catch::Contains("no negative principal moment"));

    // A fluid shape cannot be a body.
    RigidBodies bodies(ModelSetup{
        simulationCase,
        Dictionary::parse("a { shapes (water); motion sinusoidal; amplitude (0.1 0 0); omega 1; }", "rigidBodiesCoeffs"),
        kernel2});
    ParticleFields particles(2);
    particles.add<label>("shape") = {0, 1};
    particles.type() = {1, 0};
    std::vector<Vector> acceleration(2, Vector::Zero());
    const NeighbourList none;
    StepContext context{kernel2, particles, none, 0, 1e-3, 0, 1000};
    CHECK_THROWS_WITH(bodies.move(context, acceleration),
                      Catch::Contains("shape 'water' of body 'a' holds fluid particles"));
}
