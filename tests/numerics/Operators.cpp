// Lattice constants and the MPS operators on perfect lattices, against analytic values.

#include "LatticeHelpers.hpp"

#include "numerics/operators/KernelConstants.hpp"
#include "numerics/operators/Operators.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

using namespace mps;
using namespace mps::numerics;

namespace {

// A 15 x 15 lattice block at l0 = 0.01 m with the default radii and every particle taking part.
struct Block {
    scalar l0 = 0.01;
    std::vector<Vector> x = test::squareLattice(15, 15, l0);
    KernelConstants kernel = KernelConstants::make(2, l0, {2.1, 2.1, 4.0});
    NeighbourList list = test::bruteForceNeighbours(x, kernel.maxRadius());
    std::vector<std::uint8_t> all = test::allOf(x.size());
};

constexpr scalar rhoG = 9810;

// 5 + slope.x and |x|^2 at the points: a field the gradient must get exactly, and one whose
// Laplacian is 2 d.
std::pair<std::vector<scalar>, std::vector<scalar>> linearAndQuadratic(const std::vector<Vector>& x,
                                                                       const Vector& slope)
{
    std::vector<scalar> linear(x.size());
    std::vector<scalar> quadratic(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        linear[i] = 5.0 + slope.dot(x[i]);
        quadratic[i] = x[i].squaredNorm();
    }
    return {linear, quadratic};
}

// Hydrostatic pressure rho g (y_top - y), zero on the block's top row.
std::vector<scalar> hydrostaticPressure(const std::vector<Vector>& x)
{
    const scalar top = x.back().y();
    std::vector<scalar> p(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        p[i] = rhoG * (top - x[i].y());
    }
    return p;
}

} // namespace

TEST_CASE("n0 and lambda of the 2D lattice match the published values", "[kernel]")
{
    const scalar l0 = 0.005;
    struct Expected { scalar re, n0, lambda; };
    for (const Expected e : {Expected{2.1, 6.5397, 1.3884}, Expected{3.1, 18.9764, 2.4485},
                             Expected{4.0, 35.6092, 3.7071}}) {
        const KernelConstants k = KernelConstants::make(2, l0, {e.re, e.re, e.re});
        CHECK(k.n0 == Approx(e.n0).epsilon(1e-4));
        CHECK(k.n0Laplacian == Approx(e.n0).epsilon(1e-4));
        CHECK(k.lambdaLaplacian / (l0 * l0) == Approx(e.lambda).epsilon(1e-4));
        CHECK(k.reLaplacian == Approx(e.re * l0));
    }
}

TEST_CASE("n0 and lambda of the 3D lattice are the sums over the particles of a cube", "[kernel][3D]")
{
    // The constants come from integer lattice offsets; here they are summed again over the
    // neighbours of a real particle, the centre of an 11^3 cube (5 l0 from every face), with
    // the weight written out: w = re / r - 1. Neighbours are strictly inside re (the points at
    // exactly 4 l0 carry w = 0; rounding must not count them).
    const scalar l0 = 0.01;
    const std::vector<Vector> x = test::cubicLattice(11, l0);
    const std::size_t centre = (5 * 11 + 5) * 11 + 5;
    for (const scalar radius : {2.1, 3.1, 4.0}) {
        const KernelConstants k = KernelConstants::make(3, l0, {radius, radius, radius});
        const scalar re = radius * l0;
        scalar sumW = 0;
        scalar sumWr2 = 0;
        int neighbours = 0;
        for (std::size_t j = 0; j < x.size(); ++j) {
            const scalar r = (x[j] - x[centre]).norm();
            if (j != centre && r < re * (1 - 1e-9)) {
                sumW += re / r - 1;
                sumWr2 += (re / r - 1) * r * r;
                ++neighbours;
            }
        }
        INFO("re = " << radius << " l0: " << neighbours << " neighbours");
        CHECK(k.n0 == Approx(sumW).epsilon(1e-12));
        CHECK(k.lambdaLaplacian == Approx(sumWr2 / sumW).epsilon(1e-12));
        CHECK(latticeNeighbourCount(3, radius) == neighbours);
    }
    CHECK(latticeNeighbourCount(3, 2.1) == 32);  // 6 at l0, 12 at sqrt 2, 8 at sqrt 3, 6 at 2
}

TEST_CASE("in 3D the gradient of a linear field is exact and the Laplacian of r^2 is 2d", "[operators][3D]")
{
    const scalar l0 = 0.01;
    const std::vector<Vector> x = test::cubicLattice(11, l0);
    const std::size_t centre = (5 * 11 + 5) * 11 + 5;  // a full 4 l0 neighbourhood
    const KernelConstants kernel = KernelConstants::make(3, l0, {2.1, 2.1, 4.0});
    const NeighbourList list = test::bruteForceNeighbours(x, kernel.maxRadius());
    const auto all = test::allOf(x.size());

    const Vector slope(3.0, -2.0, 1.5);
    const auto [linear, quadratic] = linearAndQuadratic(x, slope);
    std::vector<Vector> grad(x.size());
    gradient(list, kernel, {GradientScheme::standard, false}, x, linear, all, all, all, grad);
    CHECK((grad[centre] - slope).norm() < 1e-10 * slope.norm());

    std::vector<scalar> lap(x.size());
    laplacian(list, kernel, std::span<const scalar>(quadratic), all, all, lap);
    CHECK(lap[centre] == Approx(6.0).epsilon(1e-9));  // exact: lambda is the lattice's own

    std::vector<scalar> n(x.size());
    numberDensity(list, kernel.reNumberDensity, all, n);
    CHECK(n[centre] == Approx(kernel.n0).epsilon(1e-12));
    CHECK(n[0] < 0.5 * kernel.n0);  // a corner sees an eighth of the neighbourhood's volume
}

TEST_CASE("the gradient of a linear field is exact and the Laplacian of x^2 + y^2 is 2d",
          "[operators]")
{
    const Block block;
    const auto& [l0, x, kernel, list, all] = block;
    const std::size_t centre = 7 * 15 + 7;  // 7 l0 from every edge: a full 4 l0 neighbourhood

    const Vector slope(3.0, -2.0, 0.0);
    const auto [linear, quadratic] = linearAndQuadratic(x, slope);
    std::vector<Vector> grad(x.size());
    gradient(list, kernel, {GradientScheme::standard, false}, x, linear, all, all, all, grad);
    CHECK(grad[centre].x() == Approx(slope.x()).epsilon(1e-10));
    CHECK(grad[centre].y() == Approx(slope.y()).epsilon(1e-10));

    // The minimum-pressure variant shifts phi_i by a constant, whose contributions cancel
    // on a symmetric neighbourhood: exact here too, but not next to the edge.
    gradient(list, kernel, {GradientScheme::minimumPressure, false}, x, linear, all, all, all, grad);
    CHECK(grad[centre].x() == Approx(slope.x()).epsilon(1e-10));
    const std::size_t edge = 7;  // bottom row, no neighbours below
    CHECK(std::abs(grad[edge].y() - slope.y()) > 1.0);

    std::vector<scalar> lap(x.size());
    laplacian(list, kernel, std::span<const scalar>(quadratic), all, all, lap);
    CHECK(lap[centre] == Approx(4.0).epsilon(0.03));

    std::vector<scalar> n(x.size());
    numberDensity(list, kernel.reNumberDensity, all, n);
    CHECK(n[centre] == Approx(kernel.n0).epsilon(1e-12));
    CHECK(n[0] < 0.5 * kernel.n0);  // a corner has a quarter of the neighbourhood
}

TEST_CASE("the corrective matrix makes the gradient exact on a one-sided neighbourhood",
          "[operators]")
{
    const Block block;
    const auto& [l0, x, kernel, list, all] = block;
    // Zero on the top row, whose neighbours all lie below it.
    const std::vector<scalar> p = hydrostaticPressure(x);
    const std::size_t surface = 14 * 15 + 7;
    const std::size_t corner = 14 * 15;
    std::vector<Vector> grad(x.size());
    for (const auto scheme : {GradientScheme::standard, GradientScheme::minimumPressure}) {
        gradient(list, kernel, {scheme, false}, x, p, all, all, all, grad);
        CHECK(grad[surface].y() == Approx(-0.5 * rhoG).epsilon(0.01));  // half a neighbourhood
        gradient(list, kernel, {scheme, true}, x, p, all, all, all, grad);
        for (const std::size_t i : {surface, corner}) {
            CHECK(grad[i].y() == Approx(-rhoG).epsilon(1e-10));
            CHECK(grad[i].x() == Approx(0).margin(1e-9 * rhoG));
        }
    }
    // A particle with a single neighbour cannot be corrected: it keeps the plain operator.
    const std::vector<Vector> pair{Vector(0, 0, 0), Vector(l0, 0, 0)};
    const NeighbourList pairList = test::bruteForceNeighbours(pair, kernel.maxRadius());
    const std::vector<scalar> pairP{0, 1};
    std::vector<Vector> pairGrad(2);
    const auto both = test::allOf(2);
    gradient(pairList, kernel, {GradientScheme::standard, true}, pair, pairP, both, both, both, pairGrad);
    CHECK(std::isfinite(pairGrad[0].x()));
    CHECK(pairGrad[0].x() == Approx(kernel.dimension / kernel.n0Gradient * 1.1 / l0));
}

TEST_CASE("the hydrostatic minimum-pressure gradient leaves water at rest alone and still repels "
          "a compressed pair", "[operators]")
{
    const Block block;
    const auto& [l0, x, kernel, list, all] = block;
    const std::vector<scalar> p = hydrostaticPressure(x);
    const GradientForm hydrostatic{GradientScheme::hydrostaticMinimumPressure, true, rhoG};
    const GradientForm minimum{GradientScheme::minimumPressure, true};
    std::vector<Vector> grad(x.size());
    std::vector<Vector> minimumGrad(x.size());
    gradient(list, kernel, hydrostatic, x, p, all, all, all, grad);
    gradient(list, kernel, minimum, x, p, all, all, all, minimumGrad);
    // Every particle, bed row and corners included, feels exactly rho g; the plain minimum
    // gives the bed row (whose neighbours all lie above it, at lower pressure) an upward
    // gradient instead: a push into the bed.
    for (std::size_t i = 0; i < x.size(); ++i) {
        CHECK(grad[i].y() == Approx(-rhoG).epsilon(1e-10));
        CHECK(grad[i].x() == Approx(0).margin(1e-9 * rhoG));
    }
    const std::size_t bed = 7;
    CHECK(minimumGrad[bed].y() > 0);

    // A pair squeezed to 0.4 l0 in the middle at a pressure far above its surroundings: the
    // standard gradient has no p_j - p_i between the two to push them apart, the minimum
    // forms do (the gradient at a points towards b, so the force on a points away from it).
    std::vector<Vector> squeezed = x;
    const std::size_t a = 7 * 15 + 7;
    const std::size_t b = a + 1;
    squeezed[a].x() += 0.3 * l0;
    squeezed[b].x() -= 0.3 * l0;
    const NeighbourList squeezedList = test::bruteForceNeighbours(squeezed, kernel.maxRadius());
    std::vector<scalar> spike(p);
    spike[a] = spike[b] = p[a] + 100 * rhoG * l0;
    const Vector ab = (squeezed[b] - squeezed[a]).normalized();
    gradient(squeezedList, kernel, {GradientScheme::standard, true}, squeezed, spike, all, all, all, grad);
    const scalar standardPush = grad[a].dot(ab);
    gradient(squeezedList, kernel, hydrostatic, squeezed, spike, all, all, all, grad);
    gradient(squeezedList, kernel, minimum, squeezed, spike, all, all, all, minimumGrad);
    CHECK(grad[a].dot(ab) > 10 * std::abs(standardPush) + 10 * rhoG);
    CHECK(grad[a].dot(ab) == Approx(minimumGrad[a].dot(ab)).epsilon(0.05));
}

TEST_CASE("the divergence of a linear velocity field is exact in the interior", "[operators]")
{
    const Block block;
    const auto& [l0, x, kernel, list, all] = block;
    std::vector<Vector> u(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        u[i] = Vector(2.0 * x[i].x() + 0.5 * x[i].y(), -3.0 * x[i].y() + 1.0, 0);  // div u = -1
    }
    std::vector<scalar> div(x.size());
    divergence(list, kernel, false, x, u, all, all, div);
    CHECK(div[7 * 15 + 7] == Approx(-1.0).epsilon(1e-10));
    CHECK(std::abs(div[7] + 1.0) > 0.1);  // bottom row: half a neighbourhood
    divergence(list, kernel, true, x, u, all, all, div);
    CHECK(div[7] == Approx(-1.0).epsilon(1e-10));
}
