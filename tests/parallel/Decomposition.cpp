// The subdomains of system/decomposeParDict: every point has one owner, recursive bisection
// shares the particles equally, the halo test is the distance to a box, bad input names its
// line.
#include "parallel/Decomposition.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

using namespace mps;
using mps::parallel::Decomposition;
using mps::parallel::DecomposeSettings;

namespace {

std::vector<Vector> lattice(int nx, int ny, int nz, scalar l0)
{
    std::vector<Vector> points;
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                points.emplace_back((i + 0.5) * l0, (j + 0.5) * l0, nz > 1 ? (k + 0.5) * l0 : 0.0);
            }
        }
    }
    return points;
}

// How many boxes hold x, each holding its lower faces and not its upper ones.
int holders(const Decomposition& decomposition, const Vector& x)
{
    return static_cast<int>(std::count_if(decomposition.boxes().begin(), decomposition.boxes().end(), [&](const Bounds& b) {
        return (x.array() >= b.min.array()).all() && (x.array() < b.max.array()).all();
    }));
}

std::vector<std::int64_t> counts(const Decomposition& decomposition, const std::vector<Vector>& points)
{
    std::vector<std::int64_t> result(static_cast<std::size_t>(decomposition.size()), 0);
    for (const Vector& x : points) {
        ++result[static_cast<std::size_t>(decomposition.owner(x))];
    }
    return result;
}

DecomposeSettings read(const std::string& text, int dimension = 2)
{
    return DecomposeSettings::read(Dictionary::parse(text, "system/decomposeParDict"), dimension);
}

} // namespace

TEST_CASE("simple cuts the domain into equal boxes, every point with one owner", "[parallel][decomposition]")
{
    const Bounds domain{Vector(0, 0, 0), Vector(3, 1, 0)};
    const Decomposition d = Decomposition::simple(domain, {3, 2, 1});
    REQUIRE(d.size() == 6);
    CHECK(d.owner(Vector(0.5, 0.25, 0)) == 0);
    CHECK(d.owner(Vector(1.5, 0.25, 0)) == 1);
    CHECK(d.owner(Vector(2.5, 0.75, 0)) == 5);
    // A cut belongs to the box above it; beyond the domain the outer boxes still own.
    CHECK(d.owner(Vector(1.0, 0.25, 0)) == 1);
    CHECK(d.owner(Vector(-7, -3, 5)) == 0);
    CHECK(d.owner(Vector(9, 4, -5)) == 5);
    std::mt19937 random(3);
    std::uniform_real_distribution<scalar> coordinate(-1, 4);
    for (int n = 0; n < 2000; ++n) {
        const Vector x(coordinate(random), coordinate(random), coordinate(random));
        REQUIRE(holders(d, x) == 1);
    }
}

TEST_CASE("recursive bisection shares a lattice equally among any number of processes", "[parallel][decomposition]")
{
    const scalar l0 = 0.01;
    SECTION("2D, 60 x 30")
    {
        const std::vector<Vector> points = lattice(60, 30, 1, l0);
        for (const int parts : {1, 2, 3, 5, 8}) {
            const Decomposition d = Decomposition::recursiveBisection(points, parts, 2);
            REQUIRE(d.size() == parts);
            const auto c = counts(d, points);
            // Equal to within the lattice rows a cut cannot split (30 points a column).
            CHECK(*std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end()) <= 30 * 3);
            CHECK(std::accumulate(c.begin(), c.end(), std::int64_t{0}) == 1800);
            for (const Vector& x : points) {
                REQUIRE(holders(d, x) == 1);
            }
        }
        // Two processes: one cut across the longest extent (x), half the columns each.
        const auto two = counts(Decomposition::recursiveBisection(points, 2, 2), points);
        CHECK(two == std::vector<std::int64_t>{900, 900});
    }
    SECTION("3D, 20 x 10 x 6, in 4")
    {
        const std::vector<Vector> points = lattice(20, 10, 6, l0);
        const Decomposition d = Decomposition::recursiveBisection(points, 4, 3);
        CHECK(counts(d, points) == std::vector<std::int64_t>{300, 300, 300, 300});
        CHECK(parallel::imbalance(counts(d, points)) == 0);
    }
}

TEST_CASE("the halo test is the distance from a point to a box", "[parallel][decomposition]")
{
    const Decomposition d(std::vector<Bounds>{Bounds{Vector(0, 0, 0), Vector(1, 1, 1)}});
    CHECK(d.near(0, Vector(0.5, 0.5, 0.5), 1e-9));  // inside
    CHECK(d.near(0, Vector(1.2, 0.5, 0.5), 0.21));
    CHECK_FALSE(d.near(0, Vector(1.2, 0.5, 0.5), 0.19));
    // Past a corner: the Euclidean distance, not the largest component.
    CHECK_FALSE(d.near(0, Vector(1.2, 1.2, 0.5), 0.25));
    CHECK(d.near(0, Vector(1.2, 1.2, 0.5), 0.29));
}

TEST_CASE("the imbalance is the largest count over the mean", "[parallel][decomposition]")
{
    CHECK(parallel::imbalance(std::vector<std::int64_t>{100, 100}) == 0);
    CHECK(parallel::imbalance(std::vector<std::int64_t>{150, 50}) == Approx(0.5));
}

TEST_CASE("decomposeParDict: its settings and the errors at their lines", "[parallel][decomposition]")
{
    const DecomposeSettings s = read("numberOfSubdomains 4;\nmethod simple;\nsimpleCoeffs { n (2 2 1); }\n");
    CHECK(s.subdomains == 4);
    CHECK(s.method == parallel::DecompositionMethod::simple);
    CHECK(s.n == std::array<int, 3>{2, 2, 1});
    const DecomposeSettings r =
        read("numberOfSubdomains 3;\nmethod recursiveBisection;\nrebalance { interval 50; maxImbalance 0.2; }\n");
    CHECK(r.rebalanceInterval == 50);
    CHECK(r.maxImbalance == 0.2);

    CHECK_THROWS_WITH(read("numberOfSubdomains 2;\nmethod slabs;\n"),
                      Catch::Contains("system/decomposeParDict:2:") &&
                          Catch::Contains("recursiveBisection"));
    CHECK_THROWS_WITH(read("numberOfSubdomains 4;\nmethod simple;\nsimpleCoeffs { n (2 1 1); }\n"),
                      Catch::Contains("decomposeParDict:3:") && Catch::Contains("makes 2 boxes, but numberOfSubdomains is 4"));
    CHECK_THROWS_WITH(read("numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (1 1 2); }\n"),
                      Catch::Contains("a 2D case has one box along z"));
    CHECK_THROWS_WITH(read("numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); }\nrebalance { interval 5; }\n"),
                      Catch::Contains("decomposeParDict:4:") && Catch::Contains("needs method recursiveBisection"));
    CHECK_THROWS_WITH(read("numberOfSubdomains 0;\nmethod simple;\n"), Catch::Contains("at least 1"));
    CHECK_THROWS_WITH(read("method simple;\n"), Catch::Contains("numberOfSubdomains"));
}
