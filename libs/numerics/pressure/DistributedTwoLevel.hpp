#pragma once
// Description
//     The two-level preconditioner of TwoLevelPreconditioner.hpp over the processes of a
//     parallel run, for PETSc's conjugate gradients (`solver PETSc; preconditioner
//     twoLevel;`):
//         P^-1 r = D^-1 r + Z E^-1 Z^T r,   E = Z^T M Z,   M = -A.
//     - Each process aggregates its own unknowns (Aggregation.hpp); an aggregate never
//       crosses to another process.
//     - The aggregates of the halo's unknowns come from their owners.
//     - Each process sums its aggregates' rows of E, and every process gathers and
//       factorises the whole of E. It is small: one unknown an aggregate, about a fifteenth
//       of the system's.
//     - An application needs one all-gather of the coarse residual.
//     The redundant coarse problem grows with the whole system, so on many processes
//     BoomerAMG or GAMG scale where this does not; on a few it costs a fraction of their
//     set-up (docs/parallel.md, "Cost").

#include "numerics/pressure/Aggregation.hpp"
#include "numerics/pressure/PressureSolver.hpp"
#include "parallel/Communicator.hpp"

#include <Eigen/SparseCholesky>

#include <cstdint>
#include <vector>

namespace mps::numerics {

class DistributedTwoLevel {
public:
    explicit DistributedTwoLevel(int depth) : depth_(depth) {}

    // A: this process's rows [0, ownedRows) of the pressure matrix (negative definite), in
    // local unknown numbering; globalIndex: every local unknown's global row (-1: dropped),
    // the own ones a permutation of this process's block of rows. Every process calls it
    // together. False when E cannot be factorised (then apply() is the diagonal alone).
    bool setUp(const parallel::Communicator& comm, const SparseMatrix& A, std::size_t ownedRows,
               const std::int64_t* globalIndex, std::size_t localUnknowns);
    // z = P^-1 r over this process's own unknowns, in local numbering; every process calls
    // it together.
    void apply(const scalar* r, scalar* z) const;

    int coarseSize() const { return coarseSize_; }

private:
    using CoarseMatrix = Eigen::SparseMatrix<scalar, Eigen::ColMajor, int>;

    int depth_;
    const parallel::Communicator* comm_ = nullptr;
    Aggregates aggregates_;
    int firstAggregate_ = 0;  // the global number of this process's aggregate 0
    int coarseSize_ = 0;
    std::vector<scalar> inverseDiagonal_;
    bool coarse_ = false;
    Eigen::SimplicialLLT<CoarseMatrix> coarseSolver_;
    std::vector<int> aggregateCounts_;  // by process
    mutable std::vector<scalar> residual_;        // this process's aggregates
    mutable Eigen::VectorXd coarseResidual_;      // all aggregates
    mutable Eigen::VectorXd coarseSolution_;
};

} // namespace mps::numerics
