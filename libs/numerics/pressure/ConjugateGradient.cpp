#include "numerics/pressure/ConjugateGradient.hpp"

#include "numerics/Parallel.hpp"
#ifdef MPS_HAVE_HYPRE
#include "numerics/pressure/BoomerAMG.hpp"
#endif
#include "numerics/pressure/TwoLevelPreconditioner.hpp"

#include <Eigen/IterativeLinearSolvers>

#include <cmath>

namespace mps::numerics {

namespace {

using Index = std::ptrdiff_t;

// (A v)_i, row i of a compressed row-major matrix.
inline scalar rowProduct(const SparseMatrix& A, Index i, const DenseVector& v)
{
    const int* columns = A.innerIndexPtr();
    const scalar* values = A.valuePtr();
    scalar sum = 0;
    for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
        sum += values[k] * v[columns[k]];
    }
    return sum;
}

// P = diag(M) (`diagonal`), or P = I (`none`, Identity).
template <bool Identity> class DiagonalPreconditioner final : public PCGPreconditioner {
public:
    DiagonalPreconditioner(const PressureSolverSettings&) {}
    bool setUp(const SparseMatrix& A) override
    {
        if (Identity) {
            inverse_ = DenseVector::Ones(A.rows());
            return true;
        }
        return invertDiagonal(A, inverse_);
    }
    void apply(const DenseVector& r, DenseVector& z) const override { z = inverse_.cwiseProduct(r); }
    const DenseVector* inverseDiagonal() const override { return &inverse_; }

private:
    DenseVector inverse_;
};

// Eigen's incomplete Cholesky factorisation of M = -A.
class IncompleteCholeskyPreconditioner final : public PCGPreconditioner {
public:
    IncompleteCholeskyPreconditioner(const PressureSolverSettings&) {}
    bool setUp(const SparseMatrix& A) override
    {
        factorisation_.compute(SparseMatrix(-A));
        return factorisation_.info() == Eigen::Success;
    }
    void apply(const DenseVector& r, DenseVector& z) const override { z = factorisation_.solve(r); }

private:
    Eigen::IncompleteCholesky<scalar> factorisation_;
};

using Constructor = Factory<PCGPreconditioner, const PressureSolverSettings&>;

const Selector<Constructor::Function>& preconditioners()
{
    static const Selector<Constructor::Function> table("PCG preconditioner", {
        {"none", Constructor::of<DiagonalPreconditioner<true>>},
        {"diagonal", Constructor::of<DiagonalPreconditioner<false>>},
        {"incompleteCholesky", Constructor::of<IncompleteCholeskyPreconditioner>},
#ifdef MPS_HAVE_HYPRE
        {"BoomerAMG", Constructor::of<BoomerAMGPreconditioner>},
#endif
        {"twoLevel", Constructor::of<TwoLevelPreconditioner>},
    });
    return table;
}

} // namespace

bool invertDiagonal(const SparseMatrix& A, DenseVector& inverse)
{
    inverse.resize(A.rows());
    bool positive = true;
#pragma omp parallel for schedule(static) reduction(&& : positive) if (A.rows() > parallelThreshold)
    for (Index i = 0; i < A.rows(); ++i) {
        scalar diagonal = 0;
        for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
            diagonal += A.innerIndexPtr()[k] == i ? -A.valuePtr()[k] : 0;
        }
        positive = positive && diagonal > 0;
        inverse[i] = 1 / diagonal;
    }
    return positive;
}

scalar PCGPreconditioner::applyAndDot(const DenseVector& r, DenseVector& z) const
{
    apply(r, z);
    const auto n = static_cast<Index>(r.size());
    scalar rz = 0;
#pragma omp parallel for schedule(static) reduction(+ : rz) if (n > parallelThreshold)
    for (Index i = 0; i < n; ++i) {
        rz += r[i] * z[i];
    }
    return rz;
}

std::unique_ptr<PCGPreconditioner> PCGPreconditioner::New(const Dictionary& pressure,
                                                          const PressureSolverSettings& settings)
{
#ifndef MPS_HAVE_HYPRE
    if (pressure.getOrDefault<std::string>("preconditioner", "") == "BoomerAMG") {
        throw pressure.error("preconditioner", "preconditioner BoomerAMG is hypre's, and this build has no hypre "
                                               "(configured with -DMPS_MPI=OFF); use twoLevel, or build with "
                                               "-DMPS_MPI=ON");
    }
#endif
    return preconditioners().select(pressure, "preconditioner", "twoLevel")(settings);
}

SolveResult conjugateGradient(const SparseMatrix& A, const DenseVector& b, DenseVector& x,
                              const PCGPreconditioner& preconditioner, scalar tolerance, int maxIter)
{
    const Index n = A.rows();
    const bool parallel = n > parallelThreshold;
    const DenseVector* inverseDiagonal = preconditioner.inverseDiagonal();
    // On M = -A and c = -b: r = c - M x = A x - b.
    DenseVector r(n), z(n), p(n), q(n);
    scalar bb = 0;
    scalar rr = 0;
#pragma omp parallel for schedule(static) reduction(+ : bb, rr) if (parallel)
    for (Index i = 0; i < n; ++i) {
        r[i] = rowProduct(A, i, x) - b[i];
        bb += b[i] * b[i];
        rr += r[i] * r[i];
    }
    if (bb == 0) {
        x.setZero();
        return {0, 0, true};
    }
    const scalar threshold = tolerance * tolerance * bb;
    // z = P^-1 r and r.z: at the start, and in every iteration for a preconditioner that is
    // not a diagonal (the loops fuse a diagonal).
    const auto precondition = [&] { return preconditioner.applyAndDot(r, z); };

    // The search direction's product comes from the recurrence M p = M z + beta M p_old, so
    // that the matrix product (of z), the new direction and p.Mp share one loop: two loops,
    // and two barriers, an iteration.
    int iterations = 0;
    scalar rz = rr > threshold ? precondition() : 0;
    scalar beta = 0;
    p.setZero();
    q.setZero();
    while (rr > threshold && iterations < maxIter) {
        scalar pq = 0;
#pragma omp parallel for schedule(static) reduction(+ : pq) if (parallel)
        for (Index i = 0; i < n; ++i) {
            p[i] = z[i] + beta * p[i];
            q[i] = -rowProduct(A, i, z) + beta * q[i];
            pq += p[i] * q[i];
        }
        if (!(pq > 0)) {
            break;  // not positive definite, or not finite
        }
        const scalar alpha = rz / pq;
        const scalar previous = rz;
        rr = 0;
        rz = 0;
        if (inverseDiagonal) {
            const DenseVector& d = *inverseDiagonal;
#pragma omp parallel for schedule(static) reduction(+ : rr, rz) if (parallel)
            for (Index i = 0; i < n; ++i) {
                x[i] += alpha * p[i];
                r[i] -= alpha * q[i];
                z[i] = d[i] * r[i];
                rr += r[i] * r[i];
                rz += r[i] * z[i];
            }
        } else {
#pragma omp parallel for schedule(static) reduction(+ : rr) if (parallel)
            for (Index i = 0; i < n; ++i) {
                x[i] += alpha * p[i];
                r[i] -= alpha * q[i];
                rr += r[i] * r[i];
            }
            if (rr > threshold) {
                rz = precondition();
            }
        }
        ++iterations;
        beta = rz / previous;
    }
    const scalar residual = std::sqrt(rr / bb);
    return {iterations, residual, residual <= tolerance && x.allFinite()};
}

} // namespace mps::numerics
