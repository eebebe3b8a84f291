#pragma once
// Description
//     Preconditioned conjugate gradients for the pressure matrix of the standard walls,
//     which is symmetric negative definite: the iterations run on M = -A (positive
//     definite) without forming it, and stop when the recursive residual |r| / |b| is at
//     most the tolerance (from the initial guess x; x = 0 when b = 0).
//
//     Written here rather than taken from Eigen for the threads: every vector operation of
//     an iteration runs on the OpenMP threads, fused into two loops each thread takes on
//     the same rows every time (Eigen's conjugate gradients run only the matrix product in
//     parallel, on rows that move between threads). In the damBreak tutorial to 0.3 s the
//     solve took 0.93 of the time of Eigen's on one thread and 0.75 on two (docs/history.md,
//     "Issue 17, second measurements").
//
//     Preconditioners (PCGPreconditioner::New): none, diagonal (fused into the loops),
//     incompleteCholesky (Eigen's IncompleteCholesky of M), BoomerAMG (hypre's multigrid,
//     pressure/BoomerAMG.hpp) and twoLevel (the diagonal with a coarse correction on
//     aggregates, pressure/TwoLevelPreconditioner.hpp; the default).

#include "numerics/pressure/PressureSolver.hpp"

#include <memory>

namespace mps::numerics {

// z = P^-1 r for a preconditioner P of M = -A.
class PCGPreconditioner {
public:
    virtual ~PCGPreconditioner() = default;
    // Builds P from A (the pressure matrix itself, not M). False when it cannot.
    virtual bool setUp(const SparseMatrix& A) = 0;
    virtual void apply(const DenseVector& r, DenseVector& z) const = 0;
    // z = P^-1 r, and returns r.z; a preconditioner may fuse the product into its last loop.
    virtual scalar applyAndDot(const DenseVector& r, DenseVector& z) const;
    // The inverse of P when P is a diagonal: then conjugateGradient fuses it into its
    // loops after the first apply().
    virtual const DenseVector* inverseDiagonal() const { return nullptr; }

    // none | diagonal | incompleteCholesky | BoomerAMG | twoLevel: `preconditioner` of the
    // `pressure` dictionary (twoLevel by default); an unknown name is an Error naming the
    // valid ones.
    static std::unique_ptr<PCGPreconditioner> New(const Dictionary& pressure, const PressureSolverSettings& settings);
};

// inverse = 1 / diag(M), M = -A: the diagonal preconditioner, and the fine level of the
// two-level one. False when a diagonal entry of M is not positive.
bool invertDiagonal(const SparseMatrix& A, DenseVector& inverse);

// Solves A x = b from the guess in x. The iterations and the recursive residual's |r|/|b|.
SolveResult conjugateGradient(const SparseMatrix& A, const DenseVector& b, DenseVector& x,
                              const PCGPreconditioner& preconditioner, scalar tolerance, int maxIter);

} // namespace mps::numerics
