#pragma once
// Description
//     A two-level preconditioner for the conjugate gradients: the diagonal of M = -A plus a
//     correction on aggregates of neighbouring unknowns,
//         P^-1 r = D^-1 r + Z E^-1 Z^T r,   E = Z^T M Z,
//     where column a of Z is 1 on the unknowns of aggregate a and 0 elsewhere (additive
//     two-level Schwarz with a piecewise-constant coarse space, as in aggregation
//     multigrid). The diagonal alone leaves the long-wave pressure modes, the ones that
//     carry a hydrostatic or impact field across the tank, to be found one neighbour per
//     iteration; the coarse problem solves them at once, so the iterations grow with the
//     aggregate's width instead of the domain's.
//
//     The aggregates are grown from the matrix graph alone (Aggregation.hpp, to
//     `aggregateDepth` neighbour hops from a seed), so the preconditioner needs no
//     positions and follows the free surface wherever it goes. Each thread aggregates its own
//     range of unknowns, so the aggregates depend on the thread count (as the reductions'
//     rounding does). E is sparse (an aggregate touches its neighbours only) and factorised
//     by a sparse Cholesky every setUp. On the 7200-particle dam break (one thread) the
//     ordering and factorisation of E and the coarse solves, the parts that run on one
//     thread, are about 14 % of the solve (a profile, 21 December 2026).
//
//     Against hypre's BoomerAMG (pressure/BoomerAMG.hpp): both keep their iterations flat
//     from 10^4 to 10^6 particles (38 and 15-17 on the dam break from rest), but a V-cycle
//     hierarchy costs more to build every step than two levels do, at every size measured
//     (docs/solver.md, "Cost").
//
// Usage: `preconditioner twoLevel;` with the PCG solver; `aggregateDepth` (default 2).

#include "numerics/pressure/Aggregation.hpp"
#include "numerics/pressure/ConjugateGradient.hpp"

#include <Eigen/SparseCholesky>

#include <vector>

namespace mps::numerics {

class TwoLevelPreconditioner final : public PCGPreconditioner {
public:
    explicit TwoLevelPreconditioner(const PressureSolverSettings& settings);

    bool setUp(const SparseMatrix& A) override;
    void apply(const DenseVector& r, DenseVector& z) const override;
    scalar applyAndDot(const DenseVector& r, DenseVector& z) const override;

    // The aggregate of each unknown after setUp (for tests).
    const std::vector<int>& aggregates() const { return aggregates_.of; }

private:
    using CoarseMatrix = Eigen::SparseMatrix<scalar, Eigen::ColMajor, int>;

    bool factoriseCoarse(const SparseMatrix& A);

    int depth_;
    DenseVector inverseDiagonal_;
    Aggregates aggregates_;
    bool coarse_ = false;  // false when E could not be factorised: the diagonal alone
    Eigen::SimplicialLLT<CoarseMatrix> coarseSolver_;
    mutable DenseVector coarseResidual_;
    mutable DenseVector coarseSolution_;
};

} // namespace mps::numerics
