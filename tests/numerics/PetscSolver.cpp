// The PETSc pressure solver on one process: each preconditioner against the direct
// solvers on real pressure matrices (CG on the standard walls' symmetric matrix, BiCGSTAB
// on the Neumann walls'), the warm start, the selection's errors, PETSc's BoomerAMG beside
// our own in one process, and the refusal of a build without PETSc.

#include "PressureColumn.hpp"

#include "numerics/pressure/PressureSolver.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mps;
using namespace mps::numerics;

namespace {

std::unique_ptr<PressureSolver> makeSolver(const std::string& entries, bool symmetric = true)
{
    const Dictionary pressure = Dictionary::parse(entries, "mpsSolution.pressure");
    return PressureSolver::New(pressure, PressureSolverSettings::read(pressure), symmetric);
}

// x from zero, with a direct solver, to 1e-12.
DenseVector directSolution(const std::string& solver, const PressureSystem& system)
{
    DenseVector x = DenseVector::Zero(static_cast<Eigen::Index>(system.size()));
    const SolveResult result = makeSolver("solver " + solver + ";")->solve(system.matrix, system.source, x);
    REQUIRE(result.converged);
    REQUIRE(result.residual < 1e-12);
    return x;
}

} // namespace

#ifdef MPS_HAVE_PETSC

namespace {

// The solve from `x`, checked converged to `tolerance`.
SolveResult solveWith(PressureSolver& solver, const PressureSystem& system, DenseVector& x, scalar tolerance)
{
    const SolveResult result = solver.solve(system.matrix, system.source, x);
    INFO(solver.description() << ": " << result.iterations << " iterations, residual " << result.residual);
    CHECK(result.converged);
    CHECK(result.residual <= tolerance);
    // The true residual (PETSc's products and ours round differently).
    const scalar residual = relativeResidual(system.matrix, system.source, x);
    CHECK(std::abs(result.residual - residual) <= 1e-14 + 1e-3 * residual);
    return result;
}

} // namespace

TEST_CASE("PETSc's conjugate gradients give CHOLMOD's pressure with each preconditioner", "[pressure][petsc]")
{
    const test::Column column(30, 30);
    const PressureSystem system = column.assemble("dummyParticles");
    const DenseVector direct = directSolution("CHOLMOD", system);
    for (const std::string preconditioner : {"BoomerAMG", "GAMG", "jacobi", "none", "twoLevel"}) {
        const auto solver =
            makeSolver("solver PETSc; preconditioner " + preconditioner + "; tolerance 1e-12; maxIter 5000;");
        CHECK(solver->description() == "PETSc CG (" + preconditioner + ")");
        CHECK(solver->distributed());
        DenseVector x = DenseVector::Zero(direct.size());
        const SolveResult result = solveWith(*solver, system, x, 1e-12);
        INFO(preconditioner << ": " << result.iterations << " iterations");
        CHECK((x - direct).norm() <= 1e-8 * direct.norm());
        if (preconditioner == "BoomerAMG" || preconditioner == "GAMG") {
            CHECK(result.iterations <= 40);  // multigrid: tens, where jacobi takes hundreds
        }
        if (preconditioner == "twoLevel") {
            // The same aggregates and coarse problem as PCG's own two-level preconditioner.
            const auto own = makeSolver("solver PCG; preconditioner twoLevel; tolerance 1e-12; maxIter 5000;");
            DenseVector y = DenseVector::Zero(direct.size());
            CHECK(std::abs(result.iterations - solveWith(*own, system, y, 1e-12).iterations) <= 2);
        }
    }
    // Two levels by default for conjugate gradients, BoomerAMG for BiCGSTAB.
    CHECK(makeSolver("solver PETSc;")->description() == "PETSc CG (twoLevel)");
    CHECK(makeSolver("solver PETSc;", false)->description() == "PETSc BiCGSTAB (BoomerAMG)");
}

TEST_CASE("PETSc's BiCGSTAB gives UMFPACK's pressure on the non-symmetric matrix of Neumann walls",
          "[pressure][petsc]")
{
    const test::Column column(30, 30);
    const PressureSystem system = column.assemble("neumann");
    const DenseVector direct = directSolution("UMFPACK", system);
    for (const std::string preconditioner : {"BoomerAMG", "GAMG", "jacobi"}) {
        const auto solver = makeSolver("solver PETSc; preconditioner " + preconditioner + "; tolerance 1e-12;", false);
        CHECK(solver->description() == "PETSc BiCGSTAB (" + preconditioner + ")");
        DenseVector x = DenseVector::Zero(direct.size());
        solveWith(*solver, system, x, 1e-12);
        CHECK((x - direct).norm() <= 1e-8 * direct.norm());
    }
}

TEST_CASE("PETSc starts from the given pressure: from the solution it takes at most one iteration",
          "[pressure][petsc]")
{
    const test::Column column(20, 20);
    const PressureSystem standard = column.assemble("dummyParticles");
    const PressureSystem neumann = column.assemble("neumann");
    const DenseVector standardSolution = directSolution("CHOLMOD", standard);
    const DenseVector neumannSolution = directSolution("UMFPACK", neumann);
    for (const std::string preconditioner : {"BoomerAMG", "GAMG"}) {
        const std::string entries = "solver PETSc; preconditioner " + preconditioner + "; tolerance 1e-8;";
        DenseVector x = standardSolution;
        CHECK(solveWith(*makeSolver(entries, true), standard, x, 1e-8).iterations <= 1);
        CHECK((x - standardSolution).norm() <= 1e-8 * standardSolution.norm());
        x = neumannSolution;
        CHECK(solveWith(*makeSolver(entries, false), neumann, x, 1e-8).iterations <= 1);
        CHECK((x - neumannSolution).norm() <= 1e-8 * neumannSolution.norm());
        // From zero the same solve iterates.
        x = DenseVector::Zero(standardSolution.size());
        CHECK(solveWith(*makeSolver(entries, true), standard, x, 1e-8).iterations > 1);
    }
}

TEST_CASE("PETSc stops at maxIter and says so; b = 0 gives p = 0; no unknowns is no solve", "[pressure][petsc]")
{
    const test::Column column(20, 20);
    const PressureSystem system = column.assemble("dummyParticles");
    const auto solver = makeSolver("solver PETSc; preconditioner none; tolerance 1e-10; maxIter 3;");
    DenseVector x = DenseVector::Zero(static_cast<Eigen::Index>(system.size()));
    const SolveResult stopped = solver->solve(system.matrix, system.source, x);
    CHECK_FALSE(stopped.converged);
    CHECK(stopped.iterations == 3);
    CHECK(stopped.residual > 1e-10);

    const DenseVector zero = DenseVector::Zero(x.size());
    x.setOnes();
    const SolveResult none = solver->solve(system.matrix, zero, x);
    CHECK(none.converged);
    CHECK(none.iterations == 0);
    CHECK(x.isZero(0));

    const SparseMatrix empty(0, 0);
    DenseVector nothing(0);
    CHECK(solver->solve(empty, DenseVector(0), nothing).converged);
}

TEST_CASE("PETSc's BoomerAMG and the suite's own run in one process in either order", "[pressure][petsc][multigrid]")
{
    // Both use the one hypre library: our HYPRE_Init and PETSc's use of hypre must not
    // disturb each other, whichever starts first (the tests may run in any order).
    const test::Column column(20, 20);
    const PressureSystem system = column.assemble("dummyParticles");
    const DenseVector direct = directSolution("CHOLMOD", system);
    const auto petsc = makeSolver("solver PETSc; preconditioner BoomerAMG; tolerance 1e-12;");
    const auto ours = makeSolver("solver PCG; preconditioner BoomerAMG; tolerance 1e-12;");
    for (PressureSolver* solver : {petsc.get(), ours.get(), petsc.get(), ours.get()}) {
        DenseVector x = DenseVector::Zero(direct.size());
        INFO(solver->description());
        const SolveResult result = solver->solve(system.matrix, system.source, x);
        CHECK(result.converged);
        CHECK((x - direct).norm() <= 1e-8 * direct.norm());
    }
}

TEST_CASE("a PETSc error is an Error with PETSc's message, and the next solve works", "[pressure][petsc]")
{
    // hypre cannot build a hierarchy for a row of zeros (an unknown coupled to nothing).
    const int n = 10;
    std::vector<Eigen::Triplet<scalar>> entries;
    for (int i = 0; i < n; ++i) {
        if (i != 3) {
            entries.emplace_back(i, i, -2.0);
        }
        if (i > 0 && i != 3) {
            entries.emplace_back(i, i - 1, 1.0);
            entries.emplace_back(i - 1, i, 1.0);
        }
    }
    SparseMatrix A(n, n);
    A.setFromTriplets(entries.begin(), entries.end());
    DenseVector x = DenseVector::Zero(n);
    const auto solver = makeSolver("solver PETSc; preconditioner BoomerAMG;");
    CHECK_THROWS_WITH(solver->solve(A, DenseVector::Ones(n), x),
                      Catch::StartsWith("PETSc: KSPSolve failed: Error in external library: ") &&
                          Catch::Contains("PCSetUp_HYPRE"));
    // hypre's error flag outlives the failed solve unless cleared: the next one must not see it.
    const test::Column column;
    const PressureSystem system = column.assemble("dummyParticles");
    DenseVector p = DenseVector::Zero(static_cast<Eigen::Index>(system.size()));
    CHECK(solver->solve(system.matrix, system.source, p).converged);
    const auto ours = makeSolver("solver PCG; preconditioner BoomerAMG;");
    p.setZero();
    CHECK(ours->solve(system.matrix, system.source, p).converged);
}

TEST_CASE("an unknown PETSc preconditioner names its file, line and the valid ones", "[pressure][petsc]")
{
    const Dictionary dict =
        Dictionary::parse("pressure\n{\n    solver PETSc;\n    preconditioner gamg;\n}", "mpsSolution");
    const Dictionary& pressure = dict.subDict("pressure");
    CHECK_THROWS_WITH(PressureSolver::New(pressure, PressureSolverSettings::read(pressure)),
                      "mpsSolution:4: keyword 'preconditioner' in dictionary 'mpsSolution.pressure': unknown PETSc "
                      "preconditioner 'gamg'; valid names: BoomerAMG GAMG jacobi none twoLevel; did you mean 'GAMG'?");
}

#else

TEST_CASE("a build without PETSc refuses the PETSc solver and says why", "[pressure][petsc]")
{
    const Dictionary dict = Dictionary::parse("pressure\n{\n    solver PETSc;\n}", "mpsSolution");
    const Dictionary& pressure = dict.subDict("pressure");
    CHECK_THROWS_WITH(PressureSolver::New(pressure, PressureSolverSettings::read(pressure)),
                      "mpsSolution:3: keyword 'solver' in dictionary 'mpsSolution.pressure': solver PETSc: this "
                      "build has no PETSc (configured with -DMPS_MPI=OFF); use PCG, or build with -DMPS_MPI=ON");
    // The direct solvers stay, to compare against.
    const test::Column column;
    const PressureSystem system = column.assemble("dummyParticles");
    const DenseVector lu = directSolution("UMFPACK", system);
    CHECK((directSolution("CHOLMOD", system) - lu).norm() < 1e-9 * lu.norm());
}

#endif
