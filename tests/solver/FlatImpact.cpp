// A block of water moving flat into a wall, with Neumann wall layers: one projection step
// is the pressure-impulse problem of incompressible impact (Cooker & Peregrine 1995, J.
// Fluid Mech. 297), so the velocities it leaves are checked against that problem's series
// solution, and so is the way the fastest of them, where the free surface meets the wall,
// grows with the resolution.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

using namespace mps;

namespace {

constexpr scalar rho = 1000;
constexpr scalar speed = 1;  // towards the wall, m/s

// The pressure impulse P of a rectangle 0 < X < length, 0 < Y < height moving at -speed
// in x and stopped by the wall X = 0 (dP/dX = -rho speed there), on an impermeable bed
// (dP/dY = 0 at Y = 0), free at X = length and Y = height (P = 0). With k = (n + 1/2) pi / height,
//     P = sum 2 rho speed (-1)^n / (height k^2) cos(k Y) sinh(k (length - X)) / cosh(k length),
// and the impact changes the velocity by -grad P / rho.
struct PressureImpulse {
    scalar length;
    scalar height;

    // X > 0: at the wall itself the series does not decay.
    Vector velocityChange(scalar X, scalar Y) const
    {
        Vector change = Vector::Zero();
        for (int n = 0; n < 1000000; ++n) {
            const scalar k = (n + 0.5) * std::numbers::pi / height;
            // cosh(k (length - X)) / cosh(k length) and sinh(..) / cosh(..), without overflow.
            const scalar decay = std::exp(-k * X);
            const scalar mirror = std::exp(-k * (2 * length - X));
            const scalar norm = 1 + std::exp(-2 * k * length);
            const scalar coefficient = 2 * speed * (n % 2 == 0 ? 1 : -1) / (height * k);
            change.x() += coefficient * std::cos(k * Y) * (decay + mirror) / norm;
            change.y() += coefficient * std::sin(k * Y) * (decay - mirror) / norm;
            if (decay < 1e-12) {
                break;
            }
        }
        return change;
    }
};

struct ImpactResult {
    scalar rmsError = 0;      // RMS of |du - du_theory| over the block, in units of the speed
    scalar cornerRise = 0;    // du_y of the top particle beside the wall, in units of the speed
    scalar cornerTheory = 0;  // the theory's du_y there
};

// One step of a block 0.1 m high and three times as long, `rows` particles high, moving
// at `speed` into the left wall of the tank it sits in.
// `walls`: the wallBoundary of the run.
ImpactResult impact(int rows, const std::string& walls)
{
    test::TankSpec spec;
    spec.l0 = 0.1 / rows;
    spec.fluidRows = rows;
    spec.fluidColumns = 3 * rows;
    spec.tankColumns = 4 * rows;
    spec.tankRows = 2 * rows;
    const scalar deltaT = 1e-3 * spec.l0 / speed;  // the block moves a thousandth of l0
    ParticleFields fields = test::makeTank(spec);
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields.isFluid(i)) {
            fields.U()[i] = Vector(-speed, 0, 0);
        }
    }
    test::CaseFiles files(spec);
    files.text["constant/g"] = "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 0);\n";
    files.text["constant/mpsModels"] = "models ();\n";
    std::ostringstream oneStep;  // later entries win over the shared controlDict's
    oneStep.precision(17);
    oneStep << "endTime " << deltaT << ";\ndeltaT " << deltaT << ";\nadjustTimeStep no;\n"
            << "writeControl timeStep;\nwriteInterval 1;\nwritePrecision 17;\n";
    files.text["system/controlDict"] += oneStep.str();
    // The impact is the projection's alone: the density source and the artificial
    // compressibility grow as 1/deltaT^2 and would dominate so short a step (the first
    // sets the pressure of the lattice's thinner neighbourhoods under the surface, the
    // second confines the pressure to the distance sound travels in the step, 1.5 cm at
    // 20 rows). At the solver's own steps both are small beside an impact. (ECS, which
    // needs the last step's n, is zero in a first step.)
    files.text["system/mpsSchemes"] += "pressureEquation { relaxation 0; compressibility 0; }\n"
                                       "wallBoundary " + walls + ";\n";
    const auto root = test::scratchCase("flatImpact-" + walls + std::to_string(rows));
    files.write(root, fields);
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);
    const Case impactCase(root);
    const ParticleFields after = readTimeFolder(impactCase, impactCase.times().back().name);

    // The theory's rectangle: wall and bed at the tank's faces, half a spacing beyond the
    // first fluid row (the Neumann jump spans wall particle to fluid partner); the free
    // faces through the outermost particles (their pressure is zero).
    const PressureImpulse theory{(spec.fluidColumns - 0.5) * spec.l0, (rows - 0.5) * spec.l0};
    ImpactResult result;
    scalar sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < after.size(); ++i) {
        if (!after.isFluid(i)) {
            continue;
        }
        const Vector& x = after.position()[i];
        const Vector change = (after.U()[i] - Vector(-speed, 0, 0)) / speed;
        const Vector expected = theory.velocityChange(x.x(), x.y()) / speed;
        sum += (change - expected).squaredNorm();
        ++count;
        if (x.x() < spec.l0 && x.y() > (rows - 1) * spec.l0) {
            result.cornerRise = change.y();
            result.cornerTheory = expected.y();
        }
    }
    REQUIRE(count == spec.fluidRows * spec.fluidColumns);
    result.rmsError = std::sqrt(sum / count);
    return result;
}

} // namespace

TEST_CASE("a block stopped flat by a wall leaves the velocities of pressure-impulse theory",
          "[solver][impact]")
{
    // Measured: RMS error 0.018, 0.0098, 0.0058 of the speed at 10, 20, 40 rows, first
    // order. With the paper's 4 l0 Laplacian it is 0.12, 0.11, 0.087: the Laplacian misses
    // whole rows beyond the free surface, the pressure under it comes out up to 65 % too
    // high and the surface particles rise up to 1.6 times too fast.
    const ImpactResult coarse = impact(10, "neumannLayers");
    const ImpactResult medium = impact(20, "neumannLayers");
    const ImpactResult fine = impact(40, "neumannLayers");
    CHECK(coarse.rmsError < 0.04);
    CHECK(medium.rmsError < 0.8 * coarse.rmsError);
    CHECK(fine.rmsError < 0.8 * medium.rmsError);

    // Where the free surface meets the wall the theory's velocity is singular: the top
    // particle beside the wall rises at (2/pi) ln(height/l0) times the speed plus a
    // constant, so each halving of l0 adds (2/pi) ln 2 = 0.44 of it. The fastest particle
    // of a flat impact is set by the resolution, in the theory as in the method.
    // Measured: 1.85, 2.32, 2.79 against the theory's 2.03, 2.49, 2.94 at those particles
    // (with the 4 l0 Laplacian 2.57, 3.36, 4.16: 0.8 more per halving).
    INFO("corner rise " << coarse.cornerRise << ", " << medium.cornerRise << ", " << fine.cornerRise
                        << " against " << coarse.cornerTheory << ", " << medium.cornerTheory << ", "
                        << fine.cornerTheory);
    for (const ImpactResult* r : {&coarse, &medium, &fine}) {
        CHECK(r->cornerRise == Approx(r->cornerTheory).epsilon(0.15));
    }
    const scalar perHalving = 2 / std::numbers::pi * std::log(2.0);
    CHECK(medium.cornerRise - coarse.cornerRise == Approx(perHalving).epsilon(0.15));
    CHECK(fine.cornerRise - medium.cornerRise == Approx(perHalving).epsilon(0.15));
}

// Issue 16: the default method's walls (wall particles in the pressure equation, dummy layers
// in the number density) do not give this impulse. Measured 21 December 2026: RMS error 0.106,
// 0.149, 0.176 of the speed at 10, 20, 40 rows (growing, where the Neumann layers converge at
// first order), the corner rising 2.16, 2.88, 3.59 against the theory's 2.03, 2.49, 2.94. The
// wall particles' Laplacian lacks the dummies' side of its neighbourhood, so the wall row does
// not carry the impact's Neumann condition dp/dn = -rho du/dt.n.
TEST_CASE("a block stopped flat by dummy-particle walls leaves the velocities of pressure-impulse theory "
          "(open target)",
          "[solver][impact][!mayfail]")
{
    const ImpactResult coarse = impact(10, "dummyParticles");
    const ImpactResult medium = impact(20, "dummyParticles");
    INFO("RMS error " << coarse.rmsError << ", " << medium.rmsError);
    CHECK(coarse.rmsError < 0.04);
    CHECK(medium.rmsError < 0.8 * coarse.rmsError);
}
