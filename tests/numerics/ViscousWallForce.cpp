// The viscous force of the fluid on wall particles (laminarViscosity in a case with
// bodies): the exact momentum flux of a linear shear through a flat wall, and the exchange
// of momentum between fluid and walls, which must cancel.

#include "LatticeHelpers.hpp"
#include "ScratchCase.hpp"

#include "core/Case.hpp"
#include "numerics/models/LaminarViscosity.hpp"
#include "numerics/models/RigidBodies.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mps;
using namespace mps::numerics;

namespace {

constexpr scalar l0 = 0.01;
constexpr scalar rho = 1000;
constexpr scalar nu = 1e-3;
constexpr int columns = 20;
constexpr int wallRows = 4;   // deeper than the Laplacian's 3.1 l0
constexpr int fluidRows = 4;

const KernelConstants kernel = KernelConstants::make(2, l0, {2.1, 2.1, 3.1});

// columns x (wallRows + fluidRows) lattice points, the lowest wallRows rows wall particles,
// the wall's surface at y = 0 halfway between the rows.
ParticleFields wallAndFluid()
{
    ParticleFields particles(static_cast<std::size_t>(columns * (wallRows + fluidRows)));
    std::size_t i = 0;
    for (int row = 0; row < wallRows + fluidRows; ++row) {
        for (int column = 0; column < columns; ++column, ++i) {
            particles.position()[i] = Vector(column * l0, (row - wallRows + 0.5) * l0, 0);
            particles.type()[i] = static_cast<label>(row < wallRows ? ParticleType::wall : ParticleType::fluid);
        }
    }
    return particles;
}

struct ViscousCase {
    test::ScratchCase scratch{"viscousWallForce"};
    ViscousCase(bool bodies)
    {
        scratch.write("constant/physicalProperties", "rho 1000;\nnu 1e-3;\n");
        scratch.write("constant/mpsModels", bodies ? "models (laminarViscosity rigidBodies);\n"
                                                     "rigidBodiesCoeffs { plate { shapes (plate); motion floating; } }\n"
                                                   : "models (laminarViscosity);\n");
    }
};

} // namespace

TEST_CASE("a linear shear over a wall gives the wall mu gamma per unit area", "[models][viscosity]")
{
    // u = gamma y on both sides of the wall's surface: each pair crossing the surface carries
    // m nu L w gamma dy, and on the lattice their sum per column is rho nu gamma l0 exactly.
    const ViscousCase setup(true);
    const Case simulationCase(setup.scratch.root);
    LaminarViscosity viscosity(ModelSetup{simulationCase, Dictionary(), kernel});
    ParticleFields particles = wallAndFluid();
    const scalar gamma = 3.0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        particles.U()[i] = Vector(gamma * particles.position()[i].y(), 0, 0);
    }
    const NeighbourList list = test::bruteForceNeighbours(particles.position(), kernel.maxRadius());
    StepContext context{kernel, particles, list, 0, 1e-4, 0, rho};
    std::vector<Vector> acceleration(particles.size(), Vector::Zero());
    viscosity.addAcceleration(context, acceleration);

    REQUIRE(particles.has(RigidBodies::viscousForceField));
    const auto& force = particles.get<Vector>(RigidBodies::viscousForceField);
    // A column whose neighbourhood is whole: 3.1 l0 from either end.
    for (const int column : {5, 10, 14}) {
        Vector sum = Vector::Zero();
        for (int row = 0; row < wallRows; ++row) {
            sum += force[static_cast<std::size_t>(row * columns + column)];
        }
        CAPTURE(column);
        CHECK(sum.x() == Approx(rho * nu * gamma * l0).epsilon(1e-10));
        CHECK(sum.y() == Approx(0).margin(1e-12));
    }
    // Fluid particles carry no such force.
    CHECK(force[static_cast<std::size_t>(wallRows * columns + 10)].norm() == 0);
}

TEST_CASE("the viscous forces of fluid and walls cancel: momentum is exchanged, not made", "[models][viscosity]")
{
    const ViscousCase setup(true);
    const Case simulationCase(setup.scratch.root);
    LaminarViscosity viscosity(ModelSetup{simulationCase, Dictionary(), kernel});
    ParticleFields particles = wallAndFluid();
    std::mt19937 random(7);
    std::uniform_real_distribution<scalar> speed(-1, 1);
    for (Vector& u : particles.U()) {
        u = Vector(speed(random), speed(random), 0);
    }
    const NeighbourList list = test::bruteForceNeighbours(particles.position(), kernel.maxRadius());
    StepContext context{kernel, particles, list, 0, 1e-4, 0, rho};
    std::vector<Vector> acceleration(particles.size(), Vector::Zero());
    viscosity.addAcceleration(context, acceleration);

    const scalar mass = rho * l0 * l0;
    const auto& force = particles.get<Vector>(RigidBodies::viscousForceField);
    Vector onFluid = Vector::Zero();
    Vector onWalls = Vector::Zero();
    scalar largest = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (particles.isFluid(i)) {
            onFluid += mass * acceleration[i];
            largest = std::max(largest, mass * acceleration[i].norm());
        } else {
            onWalls += force[i];
        }
    }
    CHECK(onWalls.norm() > largest);  // the walls take a force of the fluid's size
    CHECK((onFluid + onWalls).norm() < 1e-12 * largest * static_cast<scalar>(particles.size()));
}

TEST_CASE("without bodies, laminarViscosity keeps no wall forces", "[models][viscosity]")
{
    const ViscousCase setup(false);
    const Case simulationCase(setup.scratch.root);
    LaminarViscosity viscosity(ModelSetup{simulationCase, Dictionary(), kernel});
    ParticleFields particles = wallAndFluid();
    const NeighbourList list = test::bruteForceNeighbours(particles.position(), kernel.maxRadius());
    StepContext context{kernel, particles, list, 0, 1e-4, 0, rho};
    std::vector<Vector> acceleration(particles.size(), Vector::Zero());
    viscosity.addAcceleration(context, acceleration);
    CHECK_FALSE(particles.has(RigidBodies::viscousForceField));
}
