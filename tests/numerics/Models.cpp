// The models one by one: collision, shifting, frame acceleration, and the model table.

#include "LatticeHelpers.hpp"
#include "ScratchCase.hpp"

#include "core/Case.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/models/Collision.hpp"
#include "numerics/models/FrameAcceleration.hpp"
#include "numerics/models/ModelTable.hpp"
#include "numerics/models/Shifting.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mps;
using namespace mps::numerics;

namespace {

ParticleFields twoParticles(const Vector& xj, const Vector& ui, const Vector& uj, label typeJ)
{
    ParticleFields p(2);
    p.position() = {Vector::Zero(), xj};
    p.U() = {ui, uj};
    p.type() = {0, typeJ};
    return p;
}

const KernelConstants kernel = KernelConstants::make(2, 1.0, {2.1, 2.1, 4.0});

} // namespace

TEST_CASE("collision removes the approach speed of a pair, keeping momentum", "[models][collision]")
{
    const Dictionary coeffs = Dictionary::parse("rmin 0.3;", "collisionCoeffs");
    const Case dummyCase(std::filesystem::temp_directory_path());
    Collision collision(ModelSetup{dummyCase, coeffs, kernel});

    SECTION("two fluid particles approaching")
    {
        ParticleFields p = twoParticles(Vector(0.5, 0, 0), Vector(1, 0.2, 0), Vector(-1, 0, 0), 0);
        const NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
        StepContext context{kernel, p, list, 0, 0.2, 0};  // r + v_n dt = 0.5 - 0.4 <= 0.3
        collision.collide(context);
        CHECK(p.U()[0].x() == Approx(0));
        CHECK(p.U()[1].x() == Approx(0));
        CHECK(p.U()[0].y() == Approx(0.2));  // the tangential part is kept
        CHECK((p.U()[0] + p.U()[1]).x() == Approx(0));
    }
    SECTION("a pair that does not come within rmin in the step is left alone")
    {
        ParticleFields p = twoParticles(Vector(0.5, 0, 0), Vector(1, 0, 0), Vector(-1, 0, 0), 0);
        const NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
        StepContext context{kernel, p, list, 0, 0.05, 0};  // 0.5 - 0.1 > 0.3
        collision.collide(context);
        CHECK(p.U()[0].x() == 1);
    }
    SECTION("against a wall the fluid particle takes the whole correction")
    {
        ParticleFields p = twoParticles(Vector(0, -0.4, 0), Vector(0.3, -1, 0), Vector::Zero(), 1);
        const NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
        StepContext context{kernel, p, list, 0, 0.2, 0};
        collision.collide(context);
        CHECK(p.U()[0].y() == Approx(0).margin(1e-12));
        CHECK(p.U()[0].x() == Approx(0.3));
        CHECK(p.U()[1].norm() == 0);
    }
}

TEST_CASE("shifting pushes close particles apart by (r0 - r)/2 each, walls stay", "[models][shifting]")
{
    const Dictionary coeffs = Dictionary::parse("r0 0.99;", "shiftingCoeffs");
    const Case dummyCase(std::filesystem::temp_directory_path());
    Shifting shifting(ModelSetup{dummyCase, coeffs, kernel});
    ParticleFields p = twoParticles(Vector(0.5, 0, 0), Vector::Zero(), Vector::Zero(), 0);
    NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
    StepContext context{kernel, p, list, 0, 0.01, 0};
    shifting.shift(context);
    CHECK(p.position()[0].x() == Approx(-0.245));
    CHECK(p.position()[1].x() == Approx(0.745));

    ParticleFields q = twoParticles(Vector(0.5, 0, 0), Vector::Zero(), Vector::Zero(), 1);
    list = test::bruteForceNeighbours(q.position(), 4.0);
    StepContext wallContext{kernel, q, list, 0, 0.01, 0};
    shifting.shift(wallContext);
    CHECK(q.position()[0].x() == Approx(-0.245));
    CHECK(q.position()[1].x() == 0.5);
}

TEST_CASE("shifting leaves velocities alone, adds dr/dt, or takes away the approach speed",
          "[models][shifting]")
{
    const Case dummyCase(std::filesystem::temp_directory_path());
    const scalar dt = 0.01;
    const auto shifted = [&](const std::string& velocity, ParticleFields p) {
        const Dictionary coeffs = Dictionary::parse("r0 0.99; velocity " + velocity + ";", "shiftingCoeffs");
        Shifting shifting(ModelSetup{dummyCase, coeffs, kernel});
        const NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
        StepContext context{kernel, p, list, 0, dt, 0};
        shifting.shift(context);
        return p;
    };
    // Two fluid particles 0.5 apart: the shift of particle 0 is -(0.99 - 0.5)/2 = -0.245 along x.
    const ParticleFields pair = twoParticles(Vector(0.5, 0, 0), Vector(0, 1, 0), Vector::Zero(), 0);
    for (const std::string velocity : {"unchanged", "displacement"}) {
        const ParticleFields p = shifted(velocity, pair);
        const bool displaced = velocity == "displacement";
        CHECK(p.position()[0].x() == Approx(-0.245));
        CHECK(p.U()[0].x() == Approx(displaced ? -0.245 / dt : 0).margin(1e-12));
        CHECK(p.U()[0].y() == Approx(1));
        CHECK(p.U()[1].x() == Approx(displaced ? 0.245 / dt : 0).margin(1e-12));
    }

    // approach: closing at 2 along the line of centres, the pair loses it, half each, and
    // keeps its momentum and its motion across the line; a separating pair keeps its speed.
    const ParticleFields closing = shifted("approach", twoParticles(Vector(0.5, 0, 0), Vector(1, 1, 0),
                                                                    Vector(-1, 0, 0), 0));
    CHECK(closing.U()[0].x() == Approx(0).margin(1e-12));
    CHECK(closing.U()[1].x() == Approx(0).margin(1e-12));
    CHECK(closing.U()[0].y() == Approx(1));
    const ParticleFields opening = shifted("approach", twoParticles(Vector(0.5, 0, 0), Vector(-1, 0, 0),
                                                                    Vector(1, 0, 0), 0));
    CHECK(opening.U()[0].x() == Approx(-1));
    CHECK(opening.U()[1].x() == Approx(1));
    // Against a wall particle the fluid particle takes the whole change, at most (r0 - r)/dt:
    // 100 m/s into a wall 0.9 away leaves 100 - 0.09 / 0.01 = 91.
    const ParticleFields wall = shifted("approach", twoParticles(Vector(0.9, 0, 0), Vector(100, 0, 0),
                                                                 Vector::Zero(), 1));
    CHECK(wall.U()[0].x() == Approx(91));
    CHECK(wall.U()[1].x() == 0);
    CHECK(wall.position()[1].x() == 0.9);
}

TEST_CASE("approach shifting stops a particle's approach across a wall once and lets it slide along",
          "[models][shifting]")
{
    // A bed at y = 0 (wall particles, two dummy rows below, l0 = 1) and a fluid particle at
    // (0.5, 0.85), 0.986 from the two wall particles below it, sliding at 1 and sinking at 0.5.
    ParticleFields p(1);
    p.position() = {Vector(0.5, 0.85, 0)};
    p.U() = {Vector(1, -0.5, 0)};
    p.type() = {0};
    for (int layer = 0; layer < 3; ++layer) {
        for (int column = -5; column <= 5; ++column) {
            const auto i = p.size();
            p.resize(i + 1);
            p.position()[i] = Vector(column, -layer, 0);
            p.type()[i] = layer == 0 ? 1 : 2;
        }
    }
    const Dictionary coeffs = Dictionary::parse("r0 0.99; velocity approach;", "shiftingCoeffs");
    const Case dummyCase(std::filesystem::temp_directory_path());
    Shifting shifting(ModelSetup{dummyCase, coeffs, kernel});
    const NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
    StepContext context{kernel, p, list, 0, 0.001, 0};
    shifting.shift(context);
    // The sinking stops (the bed's normal is y), the sliding stays: along the two lines of
    // centres the particle would have lost half its speed along the bed.
    CHECK(p.U()[0].y() == Approx(0).margin(1e-12));
    CHECK(p.U()[0].x() == Approx(1));
    CHECK(p.U()[1].isZero());
}

TEST_CASE("an unknown shifting velocity treatment lists the valid ones", "[models][shifting]")
{
    const Case dummyCase(std::filesystem::temp_directory_path());
    const Dictionary coeffs = Dictionary::parse("velocity remap;", "shiftingCoeffs");
    CHECK_THROWS_WITH(Shifting(ModelSetup{dummyCase, coeffs, kernel}),
                      Catch::Contains("remap") && Catch::Contains("unchanged") && Catch::Contains("approach"));
}

TEST_CASE("frame acceleration from a sine and from a table of the same motion", "[models][frame]")
{
    const test::ScratchCase scratch("frame");
    const scalar amplitude = 0.05, omega = 4.8332;
    std::ofstream table(scratch.root / "constant" / "motion.dat");
    table.precision(17);
    table << "# t X\n";
    for (int k = 0; k <= 4000; ++k) {
        const scalar t = k * 1e-3;
        table << t << ' ' << amplitude * std::sin(omega * t) << '\n';
    }
    table.close();
    const Case simulationCase(scratch.root);
    const Dictionary sine = Dictionary::parse(
        "motion sinusoidal; amplitude (0.05 0 0); omega 4.8332;", "frameAccelerationCoeffs");
    const Dictionary replay = Dictionary::parse("motion table; file \"motion.dat\";",
                                                "frameAccelerationCoeffs");
    const FrameAcceleration analytic(ModelSetup{simulationCase, sine, kernel});
    const FrameAcceleration measured(ModelSetup{simulationCase, replay, kernel});
    for (const scalar t : {0.1, 0.4, 1.3, 2.2, 3.05}) {
        const scalar expected = amplitude * omega * omega * std::sin(omega * t);  // -X''
        CHECK(analytic.bodyForce(t).x() == Approx(expected).margin(1e-12));
        CHECK(measured.bodyForce(t).x() == Approx(expected).margin(2e-3 * amplitude * omega * omega));
        CHECK(measured.bodyForce(t).y() == 0);
    }
    CHECK(measured.bodyForce(5.0).norm() == 0);  // after the table: at rest
}

TEST_CASE("the model table builds only listed models and rejects unknown names", "[models]")
{
    const test::ScratchCase scratch("table");
    scratch.write("constant/g", "dimensions [0 1 -2 0 0 0 0];\nvalue (0 -9.81 0);\n");
    scratch.write("constant/mpsModels", "models (gravity shifting);\nshiftingCoeffs { r0 0.9; }\n");
    const Case simulationCase(scratch.root);
    const ModelTable table(simulationCase, kernel);
    CHECK(table.models().size() == 2);
    CHECK(table.has("gravity"));
    CHECK_FALSE(table.has("laminarViscosity"));
    CHECK(table.at(Stage::shifting).size() == 1);
    CHECK(table.at(Stage::collision).empty());
    CHECK(table.bodyForce(0).y() == Approx(-9.81));

    scratch.write("constant/mpsModels", "models\n(\n    gravity\n    viscosity\n);\n");
    CHECK_THROWS_WITH(ModelTable(simulationCase, kernel),
                      Catch::Contains("mpsModels:4: keyword 'models' in dictionary 'mpsModels': unknown model "
                                      "'viscosity'; valid names: collision frameAcceleration gravity "
                                      "laminarViscosity rigidBodies shifting"));
}

TEST_CASE("an unknown function object type lists the registered ones", "[functionObjects]")
{
    const Dictionary functions = Dictionary::parse("probe1\n{\n    type probes;\n}\n", "controlDict.functions");
    const Case simulationCase(std::filesystem::temp_directory_path());
    CHECK_THROWS_WITH(newFunctionObjects(functions, solverFunctionObjects(), simulationCase, CaseLattice{}, "0", 6),
                      "controlDict.functions:3: keyword 'type' in dictionary 'controlDict.functions.probe1': unknown "
                      "function object type 'probes'; valid names: rigidBodyState solverStatistics");
}
