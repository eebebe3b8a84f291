// Still water in a tank, 0.2 m deep at l0 = 0.01 m: the pressure stays hydrostatic, the
// water stays at rest, no particle is lost and only the top rows are free surface.

#include "TankCase.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

using namespace mps;

namespace {

constexpr scalar g = 9.81;
constexpr scalar rho = 1000;

// The pressure at the bed (y = 0) under the middle half of the tank: the mean of the first
// fluid layer (l0/2 above it) and the bed's wall layer (l0/2 below it).
scalar bedPressure(const ParticleFields& fields, const test::TankSpec& spec)
{
    scalar sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < fields.size(); ++i) {
        const Vector& x = fields.position()[i];
        const bool central = x.x() > 0.25 * spec.tankColumns * spec.l0 && x.x() < 0.75 * spec.tankColumns * spec.l0;
        const bool bedWall = fields.type()[i] == static_cast<label>(ParticleType::wall) &&
                             std::abs(x.y() + 0.5 * spec.l0) < 1e-9;
        if (central && ((fields.isFluid(i) && x.y() < spec.l0) || bedWall)) {
            sum += fields.p()[i];
            ++count;
        }
    }
    return sum / count;
}

} // namespace

// The solver issue's still-tank target, with the default method: 2 s at rest.
TEST_CASE("still water stays hydrostatic and at rest for 2 s", "[solver][stillTank]")
{
    test::TankSpec spec;  // 20 x 20 fluid particles, l0 = 0.01 m
    const scalar depth = spec.fluidRows * spec.l0;
    const scalar width = spec.tankColumns * spec.l0;
    const scalar hydrostatic = rho * g * depth;
    const auto root = test::scratchCase("stillTank");
    test::CaseFiles files(spec);
    // Bed sensors at a quarter, half and three quarters of the width, sampled every step.
    std::ostringstream bed;
    bed << "functions { bed { type probes; fields (p); method wallSensor; writeControl timeStep; "
           "writeInterval 1; probeLocations ((" << 0.25 * width << " 0 0) (" << 0.5 * width
        << " 0 0) (" << 0.75 * width << " 0 0)); } }\n";
    files.text["system/controlDict"] += "endTime 2;\nwriteInterval 0.1;\n" + bed.str();
    files.write(root, test::makeTank(spec));

    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);

    const Case tank(root);
    const auto times = tank.times();
    REQUIRE(times.back().value == Approx(2.0));
    for (const auto& time : times) {
        const ParticleFields fields = readTimeFolder(tank, time.name);
        INFO("time " << time.name);
        REQUIRE(std::count(fields.type().begin(), fields.type().end(), 0) == spec.fluidColumns * spec.fluidRows);
        scalar maxSpeed = 0;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (fields.isFluid(i)) {
                maxSpeed = std::max(maxSpeed, fields.U()[i].norm());
            }
        }
        INFO("max speed " << maxSpeed << " m/s, sqrt(gH) = " << std::sqrt(g * depth) << " m/s");
        CHECK(maxSpeed < 0.03 * std::sqrt(g * depth));
        if (time.value >= 1.0) {
            // MPS puts p = 0 at the top particles' centres, l0/2 below the water's top: the
            // bed then reads rho g (H - l0/2), 2.5 % low at this resolution.
            const scalar p = bedPressure(fields, spec);
            INFO("bed pressure " << p << " Pa, rho g H = " << hydrostatic << " Pa");
            CHECK(std::abs(p - hydrostatic) < 0.03 * hydrostatic);
        }
    }

    // Step by step over the last second the sensors (the first fluid layer, l0 below the top
    // particles' centres) read rho g (H - l0) to 1 %: no pressure noise from step to step.
    std::ifstream probes(root / "postProcessing" / "bed" / "0" / "p");
    REQUIRE(probes);
    const scalar firstLayer = rho * g * (depth - spec.l0);
    int samples = 0;
    for (std::string line; std::getline(probes, line);) {
        std::istringstream words(line);
        scalar t = 0;
        if (line.empty() || line[0] == '#' || !(words >> t) || t < 1.0) {
            continue;
        }
        for (scalar value = 0; words >> value; ++samples) {
            INFO("time " << t << ": sensor " << value << " Pa, rho g (H - l0) = " << firstLayer << " Pa");
            CHECK(std::abs(value - firstLayer) < 0.01 * firstLayer);
        }
    }
    CHECK(samples >= 3 * 1000);

    // Free surface at the end: every flagged fluid particle is in the top row, and the top
    // row is flagged (the dry wall particles above the water are flagged too: p = 0 there).
    const ParticleFields last = readTimeFolder(tank, times.back().name);
    const auto& flags = last.get<label>("freeSurface");
    int flagged = 0;
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (flags[i] && last.isFluid(i)) {
            ++flagged;
            CHECK(last.position()[i].y() > depth - 1.5 * spec.l0);
        }
    }
    CHECK(flagged == spec.fluidColumns);
}

// The default compressibility (alpha 1e-6, a sound speed of 32 m/s) acts on p minus its
// moving mean. On p itself it holds still water compressed by alpha p / gamma, about 4 % at
// this bed, and the column, shorter by half that, carries less than rho g H: the contrast
// shows that the mean is what keeps the bed at rho g (H - l0/2) in the test above.
TEST_CASE("the compressibility term on p itself compresses still water and against its mean does not",
          "[solver][stillTank]")
{
    test::TankSpec spec;
    const scalar depth = spec.fluidRows * spec.l0;
    const scalar expected = rho * g * (depth - 0.5 * spec.l0);
    scalar bed[2] = {0, 0};
    for (int onMean = 0; onMean < 2; ++onMean) {
        const auto root = test::scratchCase(onMean ? "stillTankMean" : "stillTankOnP");
        test::CaseFiles files(spec);
        files.text["system/controlDict"] += "endTime 1;\nwriteInterval 0.5;\n";
        files.text["system/mpsSchemes"] +=
            std::string("pressureEquation { compressibilityMeanTime ") + (onMean ? "0.1" : "0") + "; }\n";
        files.write(root, test::makeTank(spec));
        const auto run = test::runTool("mpsSolve", root);
        INFO(run.tail());
        REQUIRE(run.exitCode == 0);
        bed[onMean] = bedPressure(readTimeFolder(Case(root), "1"), spec);
        std::filesystem::remove_all(root);
    }
    INFO("bed at 1 s: on p " << bed[0] << " Pa, against the mean " << bed[1] << " Pa, rho g (H - l0/2) = "
                             << expected << " Pa");
    CHECK(bed[0] < 0.98 * expected);
    CHECK(std::abs(bed[1] - expected) < 0.005 * expected);
}

TEST_CASE("still water keeps its particles, its surface and its bottom pressure over 0.1 s",
          "[solver][stillTankShort]")
{
    test::TankSpec spec;
    const scalar depth = spec.fluidRows * spec.l0;
    const auto root = test::scratchCase("stillTankShort");
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.1;\nwriteInterval 0.02;\n";
    files.write(root, test::makeTank(spec));
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);
    CHECK(run.log.find("ExecutionTime") != std::string::npos);
    CHECK(run.log.find("us per particle-step") != std::string::npos);

    const Case tank(root);
    for (const auto& time : tank.times()) {
        if (time.value < 0.02) {
            continue;
        }
        const ParticleFields fields = readTimeFolder(tank, time.name);
        CHECK(std::count(fields.type().begin(), fields.type().end(), 0) ==
              spec.fluidColumns * spec.fluidRows);
        const auto& flags = fields.get<label>("freeSurface");
        int flagged = 0;
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (flags[i] && fields.isFluid(i)) {
                ++flagged;
                CHECK(fields.position()[i].y() > depth - 1.5 * spec.l0);
            }
        }
        CHECK(flagged == spec.fluidColumns);
        // After the start-up of the first 0.05 s (gravity switched on at t = 0; with the
        // density source relaxed to 0.05 the bed reads 3.6 % low at 0.04 s, 2.5 % from 0.06 s).
        if (time.value >= 0.05 - 1e-9) {
            const scalar p = bedPressure(fields, spec);
            INFO("time " << time.name << ": bed pressure " << p << " Pa");
            CHECK(std::abs(p - rho * g * depth) < 0.03 * rho * g * depth);
        }
    }
}

TEST_CASE("in 3D, still water stays hydrostatic and at rest with the standard and the paper's walls",
          "[solver][stillTank][3D]")
{
    // 10 x 10 x 10 fluid particles at l0 = 0.02 m, 0.5 s: with the default dummy-particle
    // walls and with the paper's one-layer Neumann condition (3D normals).
    const std::string walls = GENERATE(as<std::string>{}, "dummyParticles", "neumann");
    INFO("walls: " << walls);
    test::TankSpec spec;
    spec.l0 = 0.02;
    spec.tankColumns = spec.fluidColumns = 10;
    spec.fluidRows = 10;
    spec.tankRows = 14;
    spec.tankDepth = 10;
    const scalar depth = spec.fluidRows * spec.l0;
    const auto root = test::scratchCase("stillTank3D-" + walls);
    test::CaseFiles files(spec);
    files.text["system/controlDict"] += "endTime 0.5;\nwriteInterval 0.25;\n";
    files.text["system/mpsSchemes"] += "wallBoundary " + walls + ";\n";
    const ParticleFields initial = test::makeTank(spec);
    files.write(root, initial);
    const auto run = test::runTool("mpsSolve", root);
    INFO(run.tail());
    REQUIRE(run.exitCode == 0);

    const ParticleFields last = readTimeFolder(Case(root), "0.5");
    REQUIRE(last.size() == initial.size());
    scalar maxSpeed = 0;
    scalar sum = 0;
    int count = 0;
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (!last.isFluid(i)) {
            continue;
        }
        maxSpeed = std::max(maxSpeed, last.U()[i].norm());
        const Vector& x = last.position()[i];
        const bool central = std::abs(x.x() - 0.1) < 0.05 && std::abs(x.z() - 0.1) < 0.05;
        if (central && x.y() < spec.l0) {  // the first layer, l0/2 above the bed
            sum += last.p()[i];
            ++count;
        }
    }
    REQUIRE(count > 0);
    // At rest as the 2D tank (3 % of sqrt(g H)); the first layer at rho g (H - l0), the top
    // particles' centres (p = 0) sitting l0/2 below the water's top, within 2 % of rho g H.
    CHECK(maxSpeed < 0.03 * std::sqrt(g * depth));
    const scalar firstLayer = sum / count;
    INFO("first layer " << firstLayer << " Pa, rho g (H - l0) = " << rho * g * (depth - spec.l0) << " Pa");
    CHECK(std::abs(firstLayer - rho * g * (depth - spec.l0)) < 0.02 * rho * g * depth);
}
