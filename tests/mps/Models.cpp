// The models one by one: collision, shifting, frame acceleration, and the model table.

#include "LatticeHelpers.hpp"

#include "core/Case.hpp"
#include "mps/FunctionObject.hpp"
#include "mps/models/Collision.hpp"
#include "mps/models/FrameAcceleration.hpp"
#include "mps/models/ModelTable.hpp"
#include "mps/models/Shifting.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace mps;

namespace {

struct ScratchCase {
    std::filesystem::path root;
    explicit ScratchCase(const std::string& name)
        : root(std::filesystem::temp_directory_path() /
               ("mps-test-models-" + std::to_string(::getpid()) + "-" + name))
    {
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "constant");
    }
    ~ScratchCase() { std::filesystem::remove_all(root); }
    void write(const std::string& path, const std::string& text) const
    {
        std::ofstream(root / path) << text;
    }
};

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

TEST_CASE("shifting leaves velocities alone unless correctVelocity asks for dr/dt", "[models][shifting]")
{
    const Case dummyCase(std::filesystem::temp_directory_path());
    const scalar dt = 0.01;
    for (const bool correct : {false, true}) {
        const Dictionary coeffs = Dictionary::parse(
            std::string("r0 0.99; correctVelocity ") + (correct ? "yes;" : "no;"), "shiftingCoeffs");
        Shifting shifting(ModelSetup{dummyCase, coeffs, kernel});
        ParticleFields p = twoParticles(Vector(0.5, 0, 0), Vector(0, 1, 0), Vector::Zero(), 0);
        const NeighbourList list = test::bruteForceNeighbours(p.position(), 4.0);
        StepContext context{kernel, p, list, 0, dt, 0};
        shifting.shift(context);
        // The shift of particle 0 is -(0.99 - 0.5)/2 = -0.245 along x.
        CHECK(p.U()[0].x() == Approx(correct ? -0.245 / dt : 0).margin(1e-12));
        CHECK(p.U()[0].y() == Approx(1));
        CHECK(p.U()[1].x() == Approx(correct ? 0.245 / dt : 0).margin(1e-12));
    }
}

TEST_CASE("frame acceleration from a sine and from a table of the same motion", "[models][frame]")
{
    const ScratchCase scratch("frame");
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
    const ScratchCase scratch("table");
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

    scratch.write("constant/mpsModels", "models (gravity viscosity);\n");
    CHECK_THROWS_WITH(ModelTable(simulationCase, kernel),
                      Catch::Contains("unknown model 'viscosity'") &&
                          Catch::Contains("gravity laminarViscosity collision shifting frameAcceleration"));
}

TEST_CASE("an unknown function object type lists the registered ones", "[functionObjects]")
{
    FunctionObjectRegistry registry;
    addSolverFunctionObjects(registry);
    const Dictionary functions = Dictionary::parse("probe1 { type probes; }", "functions");
    const Case simulationCase(std::filesystem::temp_directory_path());
    CHECK_THROWS_WITH(registry.create(functions, simulationCase, "0"),
                      Catch::Contains("unknown function object type 'probes'") &&
                          Catch::Contains("solverStatistics"));
    CHECK_THROWS_WITH(registry.add("solverStatistics", nullptr), Catch::Contains("twice"));
}
