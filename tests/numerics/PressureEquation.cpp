// The pressure Poisson system: hydrostatic pressure in a column, agreement of the solvers,
// the symmetry of each wall treatment, and the signs of the error-compensating source.

#include "LatticeHelpers.hpp"
#include "PressureColumn.hpp"

#include "numerics/pressure/DensityErrorCompensation.hpp"
#include "numerics/freeSurface/FreeSurface.hpp"
#include "numerics/operators/Operators.hpp"
#include "numerics/pressure/PressurePoisson.hpp"
#include "numerics/pressure/PressureSolver.hpp"
#include "numerics/pressure/TwoLevelPreconditioner.hpp"
#include "numerics/walls/NeumannWalls.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <sstream>

using namespace mps;
using namespace mps::numerics;

namespace {

using test::Column;

SolveResult solveWith(const std::string& solver, const PressureSystem& system, const std::string& preconditioner,
                      scalar tolerance, DenseVector& x)
{
    std::ostringstream text;
    text << "solver " << solver << "; preconditioner " << preconditioner << "; tolerance " << tolerance << ";";
    const Dictionary pressure = Dictionary::parse(text.str(), "mpsSolution.pressure");
    x = DenseVector::Zero(static_cast<Eigen::Index>(system.size()));
    const SolveResult result = PressureSolver::New(pressure, PressureSolverSettings::read(pressure))
                                   ->solve(system.matrix, system.source, x);
    INFO(solver << " (" << preconditioner << "): residual " << result.residual);
    CHECK(result.converged);
    CHECK(result.residual < 10 * tolerance);
    return result;
}

DenseVector solveWith(const std::string& solver, const PressureSystem& system,
                      const std::string& preconditioner = "diagonal")
{
    DenseVector x;
    const SolveResult result = solveWith(solver, system, preconditioner, 1e-12, x);
    CHECK(result.residual < 1e-9);
    return x;
}

bool symmetric(const SparseMatrix& A)
{
    const SparseMatrix transposed = A.transpose();
    return (A - transposed).norm() <= 1e-12 * A.norm();
}

} // namespace

TEST_CASE("solvers agree, and each wall treatment gives the expected matrix", "[pressure]")
{
    const Column column;
    const PressureSystem neumann = column.assemble("neumann");
    const PressureSystem standard = column.assemble("dummyParticles");
    CHECK(symmetric(standard.matrix));

    // Neumann: unknowns only for the fluid below the surface; every first-layer wall particle
    // takes its pressure from its partner, dummies and the surface none.
    std::size_t walls = 0;
    std::size_t interior = 0;
    for (std::size_t i = 0; i < column.x.size(); ++i) {
        if (column.types[i] == 2 || column.surface[i]) {
            CHECK_FALSE(neumann.solved(i));
        }
        if (column.types[i] != 0) {
            CHECK(neumann.unknownOf[i] < 0);
        }
        walls += column.types[i] == 1 && neumann.solved(i);
        interior += column.types[i] == 0 && !column.surface[i];
    }
    CHECK(walls == 10);
    CHECK(neumann.size() == interior);

    const DenseVector reference = solveWith("UMFPACK", neumann);
    for (const std::string solver : {"BiCGSTAB", "KLU"}) {
        CHECK((solveWith(solver, neumann) - reference).norm() < 1e-7 * reference.norm());
    }
    const DenseVector lu = solveWith("UMFPACK", standard);
    CHECK((solveWith("CHOLMOD", standard) - lu).norm() < 1e-9 * lu.norm());
    for (const std::string preconditioner : {"none", "diagonal", "incompleteCholesky",
#ifdef MPS_HAVE_HYPRE
                                             "BoomerAMG",
#endif
                                             "twoLevel"}) {
        INFO("PCG (" << preconditioner << ")");
        CHECK((solveWith("PCG", standard, preconditioner) - lu).norm() < 1e-7 * lu.norm());
    }

    // A Neumann wall has p_w - p_f = rho g l0 with f the fluid particle right above.
    std::vector<scalar> p(column.x.size());
    neumann.scatter(reference, p);
    for (std::size_t i = 0; i < column.x.size(); ++i) {
        if (column.types[i] == 1) {
            CHECK(p[i] - p[i + 10] == Approx(column.rho * 9.81 * (column.x[i + 10].y() - column.x[i].y())));
        }
    }
}

namespace {

// PCG iterations to 1e-10 with `preconditioner` and with the diagonal on a 20 x 20 and an
// 80 x 80 column (16 times the unknowns), each solution checked against CHOLMOD's.
struct IterationsBySize {
    int small = 0, large = 0, diagonalSmall = 0, diagonalLarge = 0;
};

IterationsBySize iterationsBySize(const std::string& preconditioner)
{
    IterationsBySize counts;
    for (const int side : {20, 80}) {
        const Column column(side, side);
        const PressureSystem system = column.assemble("dummyParticles");
        const DenseVector direct = solveWith("CHOLMOD", system);
        DenseVector x;
        const int iterations = solveWith("PCG", system, preconditioner, 1e-10, x).iterations;
        CHECK((x - direct).norm() < 1e-8 * direct.norm());
        const int diagonal = solveWith("PCG", system, "diagonal", 1e-10, x).iterations;
        (side == 20 ? counts.small : counts.large) = iterations;
        (side == 20 ? counts.diagonalSmall : counts.diagonalLarge) = diagonal;
    }
    INFO(preconditioner << " iterations " << counts.small << " -> " << counts.large << ", diagonal "
                        << counts.diagonalSmall << " -> " << counts.diagonalLarge);
    // The diagonal preconditioner's iterations grow about as the square root of the count.
    CHECK(counts.diagonalLarge >= 3 * counts.diagonalSmall);
    return counts;
}

} // namespace

#ifdef MPS_HAVE_HYPRE
TEST_CASE("BoomerAMG gives the direct solver's pressure in iterations that hardly grow with the size",
          "[pressure][multigrid]")
{
    // Multigrid's iterations grow at most as the fourth root of the count (twice).
    const IterationsBySize counts = iterationsBySize("BoomerAMG");
    CAPTURE(counts.small, counts.large, counts.diagonalLarge);
    CHECK(counts.large <= 2 * counts.small);
    CHECK(4 * counts.large <= counts.diagonalLarge);
}
#else
TEST_CASE("a build without hypre refuses BoomerAMG and says why", "[pressure][multigrid]")
{
    const Dictionary dict = Dictionary::parse("pressure\n{\n    solver PCG;\n    preconditioner BoomerAMG;\n}",
                                              "mpsSolution");
    const Dictionary& pressure = dict.subDict("pressure");
    CHECK_THROWS_WITH(PressureSolver::New(pressure, PressureSolverSettings::read(pressure)),
                      "mpsSolution:4: keyword 'preconditioner' in dictionary 'mpsSolution.pressure': preconditioner "
                      "BoomerAMG is hypre's, and this build has no hypre (configured with -DMPS_MPI=OFF); use "
                      "twoLevel, or build with -DMPS_MPI=ON");
}
#endif

TEST_CASE("the two-level preconditioner gives the direct solver's pressure in iterations that hardly grow "
          "with the size", "[pressure][twoLevel]")
{
    // With aggregates of a fixed width the coarse problem takes the long waves, and the
    // iterations grow at most twice.
    const IterationsBySize counts = iterationsBySize("twoLevel");
    CAPTURE(counts.small, counts.large, counts.diagonalLarge);
    CHECK(counts.large <= 2 * counts.small);
    CHECK(2 * counts.large <= counts.diagonalLarge);
}

TEST_CASE("the two-level preconditioner's aggregates are connected and cover every unknown", "[pressure][twoLevel]")
{
    // 900 unknowns are aggregated on one thread, 3600 on each thread's own range.
    const int side = GENERATE(30, 60);
    const int threads = GENERATE(1, 2);
    CAPTURE(side, threads);
    const int savedThreads = omp_get_max_threads();
    omp_set_num_threads(threads);
    const Column column(side, side);
    const PressureSystem system = column.assemble("dummyParticles");
    const Dictionary dict = Dictionary::parse("preconditioner twoLevel; aggregateDepth 2;", "pressure");
    TwoLevelPreconditioner p(PressureSolverSettings::read(dict));
    REQUIRE(p.setUp(system.matrix));
    omp_set_num_threads(savedThreads);
    const std::vector<int>& aggregateOf = p.aggregates();
    REQUIRE(aggregateOf.size() == static_cast<std::size_t>(system.matrix.rows()));
    const int count = *std::max_element(aggregateOf.begin(), aggregateOf.end()) + 1;
    // Every unknown in an aggregate, each aggregate reached from its first member through
    // its own members (breadth first over the matrix graph), within two hops.
    std::vector<int> members(static_cast<std::size_t>(count), 0);
    for (const int a : aggregateOf) {
        REQUIRE(a >= 0);
        ++members[static_cast<std::size_t>(a)];
    }
    std::vector<int> reached(static_cast<std::size_t>(count), 0);
    std::vector<int> hops(aggregateOf.size(), -1);
    const SparseMatrix& A = system.matrix;
    for (int a = 0; a < count; ++a) {
        const int seed = static_cast<int>(std::find(aggregateOf.begin(), aggregateOf.end(), a) - aggregateOf.begin());
        std::vector<int> front{seed};
        hops[seed] = 0;
        reached[a] = 1;
        while (!front.empty()) {
            std::vector<int> next;
            for (const int i : front) {
                for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                    const int j = A.innerIndexPtr()[k];
                    if (aggregateOf[j] == a && hops[j] < 0) {
                        hops[j] = hops[i] + 1;
                        ++reached[a];
                        next.push_back(j);
                    }
                }
            }
            front.swap(next);
        }
    }
    CHECK(reached == members);
    CHECK(*std::max_element(hops.begin(), hops.end()) <= 2);
    // Aggregates of about the 2-hop neighbourhood: far fewer than the unknowns.
    CHECK(count * 10 < static_cast<int>(aggregateOf.size()));
    // The preconditioned residual agrees with its own product r.z.
    const DenseVector r = DenseVector::LinSpaced(A.rows(), 1, 2);
    DenseVector z;
    const scalar rz = p.applyAndDot(r, z);
    CHECK(rz == Approx(r.dot(z)).epsilon(1e-12));
    CHECK(rz > 0);
}

TEST_CASE("the two-level preconditioner sets up on no unknowns and refuses a depth below one", "[pressure][twoLevel]")
{
    const Dictionary dict = Dictionary::parse("preconditioner twoLevel; aggregateDepth 2;", "pressure");
    TwoLevelPreconditioner p(PressureSolverSettings::read(dict));
    // No unknowns at all (every particle on the free surface): nothing to aggregate.
    const SparseMatrix empty(0, 0);
    REQUIRE(p.setUp(empty));
    DenseVector none(0);
    DenseVector z;
    p.apply(none, z);
    CHECK(z.size() == 0);

    const Dictionary zero = Dictionary::parse("preconditioner twoLevel; aggregateDepth 0;", "pressure");
    CHECK_THROWS_WITH(PressureSolverSettings::read(zero), Catch::Contains("aggregateDepth must be at least 1"));
}

TEST_CASE("an unknown BoomerAMG setting names its file, line and the valid ones", "[pressure][multigrid]")
{
    const Dictionary coarsening = Dictionary::parse(
        "pressure\n{\n    solver PCG;\n    preconditioner BoomerAMG;\n    coarsening RS;\n}", "mpsSolution");
    CHECK_THROWS_WITH(PressureSolverSettings::read(coarsening.subDict("pressure")),
                      "mpsSolution:5: keyword 'coarsening' in dictionary 'mpsSolution.pressure': unknown BoomerAMG "
                      "coarsening 'RS'; valid names: Falgout HMIS PMIS");
    const Dictionary smoother = Dictionary::parse("smoother l1GaussSeidl;", "pressure");
    CHECK_THROWS_WITH(PressureSolverSettings::read(smoother),
                      Catch::Contains("unknown BoomerAMG smoother 'l1GaussSeidl'; valid names: Chebyshev GaussSeidel "
                                      "l1GaussSeidel l1Jacobi; did you mean 'l1GaussSeidel'?"));
    const Dictionary threshold = Dictionary::parse("strongThreshold 1.5;", "pressure");
    CHECK_THROWS_WITH(PressureSolverSettings::read(threshold),
                      Catch::Contains("strongThreshold must lie between 0 and 1, not 1.5"));
}

TEST_CASE("the default pressure solver: two-level conjugate gradients for a symmetric matrix, else BiCGSTAB",
          "[pressure]")
{
    const Dictionary empty = Dictionary::parse("", "pressure");
    CHECK(PressureSolver::New(empty, {}, true)->description() == "PCG (twoLevel)");
    CHECK(PressureSolver::New(empty, {}, false)->description() == "BiCGSTAB (diagonal)");
    const Dictionary pcg = Dictionary::parse("solver PCG;", "pressure");
    CHECK(PressureSolver::New(pcg, {}, true)->description() == "PCG (twoLevel)");
    const Dictionary bicgstab = Dictionary::parse("solver BiCGSTAB;", "pressure");
    CHECK(PressureSolver::New(bicgstab, {}, true)->description() == "BiCGSTAB (diagonal)");
}

TEST_CASE("an unknown pressure solver lists the valid ones", "[pressure]")
{
    const Dictionary dict = Dictionary::parse("pressure\n{\n    solver GMRES;\n}", "mpsSolution");
#ifdef MPS_HAVE_PETSC
    const std::string names = "BiCGSTAB CHOLMOD KLU PCG PETSc UMFPACK";
#else
    const std::string names = "BiCGSTAB CHOLMOD KLU PCG UMFPACK";
#endif
    CHECK_THROWS_WITH(PressureSolver::New(dict.subDict("pressure"), {}),
                      "mpsSolution:3: keyword 'solver' in dictionary 'mpsSolution.pressure': unknown pressure "
                      "solver 'GMRES'; valid names: " + names);
}

TEST_CASE("a preconditioner of the other iterative solver is refused", "[pressure]")
{
    const Dictionary pcg = Dictionary::parse("solver PCG; preconditioner ILUT;", "pressure");
#ifdef MPS_HAVE_HYPRE
    const std::string pcgNames = "BoomerAMG diagonal incompleteCholesky none twoLevel";
#else
    const std::string pcgNames = "diagonal incompleteCholesky none twoLevel";
#endif
    CHECK_THROWS_WITH(PressureSolver::New(pcg, {}),
                      Catch::Contains("unknown PCG preconditioner 'ILUT'; valid names: " + pcgNames));
    const Dictionary bicgstab = Dictionary::parse("solver BiCGSTAB; preconditioner incompleteCholesky;", "pressure");
    CHECK_THROWS_WITH(PressureSolver::New(bicgstab, {}),
                      Catch::Contains("unknown BiCGSTAB preconditioner 'incompleteCholesky'; valid names: ILUT "
                                      "diagonal none"));
}

TEST_CASE("the error-compensating source pushes n back towards n0", "[pressure][ecs]")
{
    const scalar n0 = 6.5, rho = 1000, dt = 1e-3;
    // compressed and compressing; compressed but relaxing; expanded and expanding; steady at n0
    const std::vector<scalar> now{6.6, 6.6, 6.4, 6.5};
    const std::vector<scalar> before{6.55, 6.65, 6.45, 6.5};
    std::vector<scalar> source(4);
    densityErrorCompensation(now, before, n0, rho, dt, source);
    const scalar eps0 = 0.1 / n0, deps0 = 0.05 / n0;
    CHECK(source[0] == Approx(-rho / (dt * dt) * 2 * eps0 * deps0));
    CHECK(source[0] < 0);      // raises the pressure: pushes particles apart
    CHECK(source[1] == Approx(0).margin(1e-9));  // |eps| deps + |deps| eps cancel
    CHECK(source[2] > 0);      // lowers the pressure: draws particles together
    CHECK(source[3] == 0);
}

namespace {

// The pressure of a lattice (column.x, types, surface) whose fluid is predicted to u*,
// with Neumann layers and the divergence source, n* = n0.
std::vector<scalar> solveProjectionForm(Column& column, const Vector& fluidVelocity, PressureSystem& system)
{
    column.list = test::bruteForceNeighbours(column.x, column.kernel.maxRadius());
    const std::vector<scalar> n(column.x.size(), column.kernel.n0);
    std::vector<Vector> u(column.x.size(), Vector::Zero());
    std::vector<std::uint8_t> fluid(column.x.size());
    for (std::size_t i = 0; i < column.x.size(); ++i) {
        fluid[i] = column.types[i] == 0;
        u[i] = fluid[i] ? fluidVelocity : Vector::Zero();
    }
    std::vector<scalar> div(column.x.size());
    divergence(column.list, column.kernel, true, column.x, u, fluid, fluid, div);
    NeumannLayers walls({column.l0, true});  // the projection form, normals from the wall lattice
    walls.updateMasks(column.types);
    const PressureEquationInput input{column.list, column.x, column.types, n, column.surface, {}, div, u,
                                      column.rho, column.dt, 1, 0, Vector(0, -9.81, 0), {}};
    assemblePressureSystem(column.kernel, walls, input, system);
    std::vector<scalar> p(column.x.size());
    system.scatter(solveWith("UMFPACK", system), p);
    return p;
}

// The Column with a 2.1 l0 Laplacian (the free surface truncates it by one weight of 0.05;
// the 4 l0 one of the paper loses whole rows near the surface and comes out 8.6 % above
// hydrostatic at the bottom, docs/history.md), its fluid moved sideways by `offset` and
// predicted to u* = (slide, -g dt), solved with Neumann layers and the divergence source.
// `floorBeyond` columns of floor are added on each side of the water.
struct ProjectionColumn {
    Column column;
    PressureSystem system;
    std::vector<scalar> p;

    ProjectionColumn(scalar slide, scalar offset, int floorBeyond)
    {
        column.kernel = KernelConstants::make(2, column.l0, {2.1, 2.1, 2.1});
        for (int b = -3; b < 0; ++b) {
            for (int k = 1; k <= floorBeyond; ++k) {
                for (const int a : {-k, 9 + k}) {
                    column.x.emplace_back((a + 0.5) * column.l0, (b + 0.5) * column.l0, 0);
                    column.types.push_back(b == -1 ? 1 : 2);
                    column.surface.push_back(0);
                }
            }
        }
        for (std::size_t i = 0; i < column.x.size(); ++i) {
            if (column.types[i] == 0) {
                column.x[i] += Vector(offset, 9.81 * column.dt * column.dt, 0);
            }
        }
        p = solveProjectionForm(column, Vector(slide, -9.81 * column.dt, 0), system);
    }

    // Every wall particle within reach of the fluid has p_w - p_f = rho g (y_f - y_w), f its
    // nearest fluid particle (the two layers under the water at least; the third is 3 l0
    // below the fluid: out of reach).
    void checkWallJumps() const
    {
        std::size_t rows = 0;
        for (std::size_t i = 0; i < column.x.size(); ++i) {
            if (column.types[i] != 0 && system.solved(i)) {
                ++rows;
                const auto f = static_cast<std::size_t>(system.partnerOf[i]);
                INFO("wall particle " << i << " at x/l0 = " << column.x[i].x() / column.l0);
                CHECK(p[i] - p[f] == Approx(column.rho * 9.81 * (column.x[f].y() - column.x[i].y())));
            }
        }
        CHECK(rows >= 20);
    }

    // The bottom row and one 5 rows up are hydrostatic.
    void checkHydrostatic() const
    {
        const scalar top = column.x[149].y();  // the top row
        for (const std::size_t i : {std::size_t{35}, std::size_t{85}}) {
            INFO("y/l0 = " << column.x[i].y() / column.l0 << ": p = " << p[i] << " Pa");
            CHECK(p[i] == Approx(column.rho * 9.81 * (top - column.x[i].y())).epsilon(0.02));
        }
    }
};

} // namespace

TEST_CASE("with Neumann layers and the divergence source, water at rest is hydrostatic",
          "[pressure]")
{
    // At rest: u* = g dt for the fluid, walls at rest, n* = n0, so only the projection
    // terms drive the pressure.
    const ProjectionColumn resting(0, 0, 0);
    resting.checkWallJumps();
    resting.checkHydrostatic();
}

TEST_CASE("with Neumann layers and the divergence source, water sliding along a wall keeps the "
          "pressure of rest", "[pressure]")
{
    // The column offset by 0.3 l0 from the wall lattice, so that a wall's nearest fluid
    // particle lies askew, on a floor reaching 4 l0 beyond the water (the normals of the
    // floor's ends lean outwards: out of reach). Sliding along the floor at 2 m/s, the
    // water must have the pressure it has at rest: the wall stops only the approach across
    // it. With the whole relative velocity in the jump, p_w - p_f carried
    // rho U (x_w - x_f)/dt, up to 6 kPa against 98 Pa.
    const ProjectionColumn resting(0, 0.003, 4);
    const ProjectionColumn sliding(2.0, 0.003, 4);
    sliding.checkWallJumps();
    const scalar bed = resting.p[35];
    for (std::size_t i = 0; i < resting.p.size(); ++i) {
        INFO("particle " << i << " (type " << resting.column.types[i] << ")");
        CHECK(sliding.p[i] == Approx(resting.p[i]).margin(1e-9 * bed));
    }
}

TEST_CASE("with Neumann layers and the divergence source, water running into a corner is stopped "
          "by the wall ahead only", "[pressure]")
{
    // A 10 x 10 block in the corner of a floor and a left wall (3 layers each) running
    // into the wall at 2 m/s, with the paper's 4 l0 Laplacian, which reaches the dummies
    // of the corner block; the floor runs on 4 l0 beyond the water, out of reach of its
    // end. Every wall particle's pressure is its partner's plus rho g (y_f - y_w); the
    // left wall and the corner block (where the condition holds both ways) add the jump
    // that stops the 2 m/s, (rho/dt) U (x_f - x_w); the floor, along which the water
    // slides, adds nothing.
    Column corner;
    corner.x.clear();
    corner.types.clear();
    test::tankCorner(10, 10, 4, corner.l0, corner.x, corner.types);
    corner.surface.clear();
    for (std::size_t i = 0; i < corner.x.size(); ++i) {
        corner.surface.push_back(corner.types[i] == 0 && corner.x[i].y() > 9 * corner.l0);  // the top row
    }
    const scalar speed = 2;
    PressureSystem system;
    const std::vector<scalar> p = solveProjectionForm(corner, Vector(-speed, -9.81 * corner.dt, 0), system);
    std::size_t ahead = 0, below = 0;
    for (std::size_t i = 0; i < corner.x.size(); ++i) {
        if (corner.types[i] == 0 || !system.solved(i)) {
            continue;
        }
        const auto f = static_cast<std::size_t>(system.partnerOf[i]);
        const Vector& xf = corner.x[f];
        const Vector& xw = corner.x[i];
        const bool wallAhead = xw.x() < 0;
        (wallAhead ? ahead : below) += 1;
        const scalar hydrostatic = corner.rho * 9.81 * (xf.y() - xw.y());
        const scalar stop = wallAhead ? corner.rho / corner.dt * speed * (xf.x() - xw.x()) : 0;
        INFO("wall particle at (" << xw.x() / corner.l0 << ", " << xw.y() / corner.l0 << ") l0, partner at ("
                                  << xf.x() / corner.l0 << ", " << xf.y() / corner.l0 << ") l0");
        CHECK(p[i] - p[f] == Approx(hydrostatic + stop));
    }
    CHECK(ahead > 20);
    CHECK(below > 20);
}
