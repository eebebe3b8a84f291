#include "PostTestCase.hpp"
#include "post/WaveGaugeSampler.hpp"
#include "post/WaveGauges.hpp"

#include <catch2/catch.hpp>

using namespace mps;
using namespace mps::post;

namespace {

constexpr scalar l0 = 0.01;

WaveGaugeSampler gauges(std::vector<Vector> locations, GaugeMethod method)
{
    auto settings = WaveGaugeSettings::defaults(2, l0);
    settings.method = method;
    return WaveGaugeSampler(std::move(locations), settings);
}

} // namespace

TEST_CASE("The wave gauges of a flat layer read its depth within l0/2", "[post][gauges]")
{
    const scalar depth = 0.1;
    const auto particles = test::hydrostaticTank(l0, 0.4, depth);
    // On a particle column, between two columns, and off the lattice; on the bed y = 0.
    const std::vector<Vector> locations{{0.105, 0, 0}, {0.2, 0, 0}, {0.3337, 0, 0}};
    for (const auto method : {GaugeMethod::connected, GaugeMethod::numberDensity}) {
        INFO(gaugeMethods().nameOf(method));
        const auto heights = gauges(locations, method).heights(particles);
        for (const scalar h : heights) {
            CHECK(std::abs(h - depth) <= l0 / 2);
        }
    }
    // A particle stands for a cell of l0: the connected height is the depth exactly.
    for (const scalar h : gauges(locations, GaugeMethod::connected).heights(particles)) {
        CHECK(h == Approx(depth).epsilon(1e-12));
    }
}

TEST_CASE("Spray above an air gap does not raise the connected gauge reading", "[post][gauges]")
{
    const scalar depth = 0.1;
    auto particles = test::hydrostaticTank(l0, 0.4, depth);
    test::addParticle(particles, Vector(0.205, depth + 3.5 * l0, 0), ParticleType::fluid);
    const auto heights = gauges({{0.2, 0, 0}}, GaugeMethod::connected).heights(particles);
    CHECK(heights[0] == Approx(depth).epsilon(1e-12));
    // A drop within connectDistance of the surface joins the column and bridges the gap
    // to the spray above it.
    test::addParticle(particles, Vector(0.205, depth + 1.5 * l0, 0), ParticleType::fluid);
    const auto touching = gauges({{0.2, 0, 0}}, GaugeMethod::connected).heights(particles);
    CHECK(touching[0] == Approx(depth + 4 * l0).epsilon(1e-12));
}

TEST_CASE("In 3D a gauge is the vertical line at its (x, z)", "[post][gauges][3D]")
{
    // A bed 0.2 m x 0.2 m: water 0.1 m deep for z < 0.1 and 0.05 m deep beyond, on a wall
    // layer. Gauges at the same x on either side of the step in z must read each side's depth.
    ParticleFields particles;
    const long cells = 20;
    for (long i = 0; i < cells; ++i) {
        for (long k = 0; k < cells; ++k) {
            const scalar x = (i + 0.5) * l0;
            const scalar z = (k + 0.5) * l0;
            test::addParticle(particles, Vector(x, -0.5 * l0, z), ParticleType::wall);
            const long rows = z < 0.1 ? 10 : 5;
            for (long j = 0; j < rows; ++j) {
                test::addParticle(particles, Vector(x, (j + 0.5) * l0, z), ParticleType::fluid);
            }
        }
    }
    const std::vector<Vector> locations{{0.1, 0, 0.05}, {0.1, 0, 0.15}, {0.1, 0, 0.1}};
    for (const auto method : {GaugeMethod::connected, GaugeMethod::numberDensity}) {
        INFO(gaugeMethods().nameOf(method));
        auto settings = WaveGaugeSettings::defaults(3, l0);
        settings.method = method;
        const auto heights = WaveGaugeSampler(locations, settings).heights(particles);
        CHECK(std::abs(heights[0] - 0.1) <= l0 / 2);
        CHECK(std::abs(heights[1] - 0.05) <= l0 / 2);
        // On the step itself the line lies between the two depths.
        CHECK(heights[2] >= 0.05 - l0 / 2);
        CHECK(heights[2] <= 0.1 + l0 / 2);
    }
}

TEST_CASE("A gauge over a dry bed reads 0", "[post][gauges]")
{
    ParticleFields particles;
    test::addBlock(particles, l0, 0, 0.1, 0, 0.2, ParticleType::fluid);
    test::addBlock(particles, l0, -0.03, 0.5, -0.03, 0, ParticleType::wall);
    // A splash high above the bed at the gauge's x.
    test::addBlock(particles, l0, 0.3, 0.32, 0.15, 0.17, ParticleType::fluid);
    for (const auto method : {GaugeMethod::connected, GaugeMethod::numberDensity}) {
        INFO(gaugeMethods().nameOf(method));
        const auto heights = gauges({{0.05, 0, 0}, {0.31, 0, 0}}, method).heights(particles);
        CHECK(std::abs(heights[0] - 0.2) <= l0 / 2);
        CHECK(heights[1] == 0);
    }
}

TEST_CASE("Wave gauge files use the probes layout with Gauge lines", "[post][gauges][format]")
{
    const auto root = test::freshFolder("gauges");
    CaseLattice lattice;
    lattice.l0 = l0;
    lattice.bounds = {Vector(-0.03, -0.03, 0), Vector(0.43, 0.3, 0)};
    const auto gaugesOf = [&](const std::string& body) {
        return test::FunctionObjectInputs{"gauges", Dictionary::parse(body, "gauges"), Case(root), lattice, "0"};
    };
    WaveGauges function(gaugesOf("type waveGauges; locations ((0.105 0 0) (0.2 0 0));"));
    test::sample(function, 0.05, test::hydrostaticTank(l0, 0.4, 0.1));
    const auto lines = test::readLines(root / "postProcessing/gauges/0/height");
    REQUIRE(lines.size() == 5);
    CHECK(lines[0] == "# Gauge 0 (0.105 0 0)");
    CHECK(lines[1] == "# Gauge 1 (0.2 0 0)");
    CHECK(lines[2] == "# Surface height above the location, method connected; 0 when dry");
    CHECK(lines[3] == "# Time        0             1            ");
    CHECK(lines[4] == "0.05          0.1           0.1          ");

    CHECK_THROWS_WITH(WaveGauges(gaugesOf("type waveGauges; locations ((0.2 0.9 0));")),
                      Catch::Contains("gauge 0 (0.2 0.9 0) is outside the domain"));
    CHECK_THROWS_WITH(WaveGauges(gaugesOf("type waveGauges; method highest; locations ((0.2 0 0));")),
                      Catch::Contains("unknown wave gauge method 'highest'; valid names: connected numberDensity"));
}
