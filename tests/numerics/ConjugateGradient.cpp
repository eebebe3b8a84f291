// The conjugate gradients of the PCG solver on a matrix with a known solution: the
// five-point Laplacian of a square grid with Dirichlet sides, negative definite like the
// pressure matrix, large enough that its loops run on threads.

#include "numerics/pressure/ConjugateGradient.hpp"

#include <catch2/catch.hpp>

#include <omp.h>

#include <vector>

using namespace mps;
using namespace mps::numerics;

namespace {

// -4 on the diagonal, 1 to each of the four neighbours inside the side x side grid.
SparseMatrix laplacian(int side)
{
    std::vector<Eigen::Triplet<scalar>> entries;
    const auto index = [side](int a, int b) { return a * side + b; };
    for (int a = 0; a < side; ++a) {
        for (int b = 0; b < side; ++b) {
            entries.emplace_back(index(a, b), index(a, b), -4.0);
            for (const auto& [da, db] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                if (a + da >= 0 && a + da < side && b + db >= 0 && b + db < side) {
                    entries.emplace_back(index(a, b), index(a + da, b + db), 1.0);
                }
            }
        }
    }
    SparseMatrix A(side * side, side * side);
    A.setFromTriplets(entries.begin(), entries.end());
    A.makeCompressed();
    return A;
}

std::unique_ptr<PCGPreconditioner> preconditioner(const std::string& name, const SparseMatrix& A)
{
    const Dictionary dict = Dictionary::parse("preconditioner " + name + ";", "pressure");
    auto p = PCGPreconditioner::New(dict, PressureSolverSettings::read(dict));
    REQUIRE(p->setUp(A));
    return p;
}

} // namespace

TEST_CASE("conjugate gradients find a known solution, on one thread and on two", "[pressure][pcg]")
{
    const SparseMatrix A = laplacian(60);  // 3600 unknowns: above the threads' threshold
    const DenseVector exact = DenseVector::LinSpaced(A.rows(), -1, 2).array().sin();
    const DenseVector b = A * exact;
    for (const std::string name : {"none", "diagonal", "incompleteCholesky",
#ifdef MPS_HAVE_HYPRE
                                   "BoomerAMG",
#endif
                                   "twoLevel"}) {
        INFO(name);
        const auto p = preconditioner(name, A);
        DenseVector solutions[2];
        for (const int threads : {1, 2}) {
            omp_set_num_threads(threads);
            DenseVector& x = solutions[threads - 1];
            x = DenseVector::Zero(A.rows());
            const SolveResult result = conjugateGradient(A, b, x, *p, 1e-10, 2000);
            CHECK(result.converged);
            CHECK(result.iterations > 0);
            CHECK(result.residual <= 1e-10);
            CHECK((b - A * x).norm() <= 1e-9 * b.norm());
            CHECK((x - exact).norm() <= 1e-7 * exact.norm());
        }
        omp_set_num_threads(1);
        CHECK((solutions[0] - solutions[1]).norm() <= 1e-8 * exact.norm());
    }
}

TEST_CASE("conjugate gradients take no step from the solution, and x = 0 for b = 0", "[pressure][pcg]")
{
    const SparseMatrix A = laplacian(20);
    const auto p = preconditioner("diagonal", A);
    const DenseVector exact = DenseVector::LinSpaced(A.rows(), 0, 1);
    DenseVector x = exact;
    SolveResult result = conjugateGradient(A, A * exact, x, *p, 1e-8, 100);
    CHECK(result.converged);
    CHECK(result.iterations == 0);
    CHECK(x == exact);

    result = conjugateGradient(A, DenseVector::Zero(A.rows()), x, *p, 1e-8, 100);
    CHECK(result.converged);
    CHECK(x.isZero(0));
}

TEST_CASE("conjugate gradients report a solve they could not finish", "[pressure][pcg]")
{
    const SparseMatrix A = laplacian(30);
    const DenseVector b = DenseVector::Ones(A.rows());
    const auto p = preconditioner("none", A);

    DenseVector x = DenseVector::Zero(A.rows());
    SolveResult result = conjugateGradient(A, b, x, *p, 1e-12, 5);
    CHECK_FALSE(result.converged);
    CHECK(result.iterations == 5);
    CHECK(result.residual > 1e-12);

    // -A is negative definite here: the first step finds p.(-A)p < 0 and stops.
    const SparseMatrix wrongSign = -A;
    x.setZero();
    result = conjugateGradient(wrongSign, b, x, *p, 1e-8, 100);
    CHECK_FALSE(result.converged);
    CHECK(result.iterations == 0);
    const Dictionary dict = Dictionary::parse("preconditioner diagonal;", "pressure");
    CHECK_FALSE(PCGPreconditioner::New(dict, PressureSolverSettings::read(dict))->setUp(wrongSign));
}
