// Walls that move (the rigidBodies model): water in a tank that heaves up and down as a
// rigid body moves with it, so its pressure is hydrostatic in the tank's frame,
// p = rho (g + a) (H - y), a the tank's upward acceleration. The pressure then carries the
// walls' acceleration: through the Neumann condition's wall term (the paper's Eq. 4) with
// Neumann walls, through the wall particles' own pressure equation with dummy-particle
// walls.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace mps;

namespace {

constexpr scalar g = 9.81;

// The mean pressure of the fluid particles of the middle half of the tank.
scalar meanFluidPressure(const ParticleFields& fields, const test::TankSpec& spec)
{
    scalar sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const scalar x = fields.position()[i].x();
        if (fields.isFluid(i) && x > 0.25 * spec.tankColumns * spec.l0 && x < 0.75 * spec.tankColumns * spec.l0) {
            sum += fields.p()[i];
            ++count;
        }
    }
    return sum / count;
}

} // namespace

TEST_CASE("water in a heaving tank feels g plus the tank's acceleration", "[solver][rigidBodies]")
{
    const std::string walls = GENERATE(as<std::string>{}, "neumannLayers", "dummyParticles");
    INFO("walls: " << walls);
    test::TankSpec spec;  // 20 x 20 fluid particles, l0 = 0.01 m
    // d = A cos(omega t): at rest at the start, accelerations -A omega^2 cos(omega t),
    // +-0.15 g at the writes (every half period).
    const scalar amplitude = 0.006, period = 0.4;
    const scalar omega = 2 * std::numbers::pi / period;
    const scalar peak = amplitude * omega * omega;
    test::CaseFiles files(spec);
    files.text["constant/mpsModels"] =
        "models (gravity rigidBodies collision shifting);\n"
        "rigidBodiesCoeffs { tank { shapes (tank); motion sinusoidal; amplitude (0 " + std::to_string(amplitude) +
        " 0); phase " + std::to_string(std::numbers::pi / 2) + "; omega " + std::to_string(omega) + "; } }\n";
    files.text["system/controlDict"] += "endTime 0.8;\nwriteInterval 0.2;\n";
    // The default method, with its dummy-particle walls or with Neumann wall layers.
    files.text["system/mpsSchemes"] += "wallBoundary " + walls + ";\n";
    const auto root = test::scratchCase("heavingTank-" + walls);
    const ParticleFields initial = test::makeTank(spec);
    files.write(root, initial);
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);

    // At t = 0.2 and 0.6 the tank accelerates up at A omega^2, at 0.4 and 0.8 down.
    // The mean pressure of a column is rho (g + a) times its mean depth, so the ratio of
    // consecutive writes is (g + A omega^2) / (g - A omega^2) = 1.35 whatever the depth.
    const scalar expected = (g + peak) / (g - peak);
    const ParticleFields upward = readTimeFolder(Case(root), "0.6");
    const ParticleFields downward = readTimeFolder(Case(root), "0.4");
    REQUIRE(upward.size() == initial.size());  // nothing lost
    const scalar ratio = meanFluidPressure(upward, spec) / meanFluidPressure(downward, spec);
    INFO("t = 0.6 against 0.4: ratio " << ratio << ", expected " << expected);
    CHECK(std::abs(ratio / expected - 1) < 0.02);  // 8 % of the acceleration's effect
    // The walls went where the motion has them, rigidly: d(t) - d(0) from where they were made.
    const scalar d = amplitude * (std::cos(omega * 0.6) - 1);
    for (std::size_t i = 0; i < upward.size(); ++i) {
        if (initial.type()[i] != static_cast<label>(ParticleType::fluid)) {
            REQUIRE(std::abs(upward.position()[i].y() - initial.position()[i].y() - d) < 1e-12);
            REQUIRE(upward.position()[i].x() == initial.position()[i].x());
        }
    }
    // And the water stays at rest relative to the tank: no particle faster than the
    // tank's largest speed A omega plus a few per cent of sqrt(g H).
    const ParticleFields last = readTimeFolder(Case(root), "0.8");
    scalar fastestRelative = 0;
    const scalar tankSpeed = -amplitude * omega * std::sin(omega * 0.8);
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (last.isFluid(i)) {
            fastestRelative = std::max(fastestRelative, (last.U()[i] - Vector(0, tankSpeed, 0)).norm());
        }
    }
    CHECK(fastestRelative < 0.05 * std::sqrt(g * spec.fluidRows * spec.l0));
}
