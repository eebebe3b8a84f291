#pragma once
// Description
//     The pressure solve by PETSc's Krylov solvers (KSP), on one process or distributed over
//     the processes of a parallel run: conjugate gradients (KSPCG) for the symmetric matrix
//     of the standard walls, BiCGSTAB (KSPBCGS) for the non-symmetric one of the Neumann
//     walls. Like CHOLMOD and PCG it solves (-A) x = -b, so that CG and the multigrid
//     preconditioners see a positive definite matrix.
//
//     Preconditioners: twoLevel (the two-level preconditioner over the processes,
//     pressure/DistributedTwoLevel.hpp; CG only, and its default), BoomerAMG (hypre's,
//     through PETSc's PCHYPRE, with the settings of pressure/BoomerAMGSettings.hpp;
//     BiCGSTAB's default), GAMG (PETSc's smoothed-aggregation multigrid), jacobi (the
//     diagonal), none. The matrix and the preconditioner are built afresh every solve: the
//     unknowns change with the free surface.
//
//     A solve converges when |b - A x| <= tolerance |b| in the unpreconditioned norm, from
//     the initial guess in x (warm start), within maxIter iterations; it reports the
//     iterations and the true relative residual over the whole system, the same on every
//     process.
//
//     PETSc is initialised by the first PETSc solver of the process (after MPI, which
//     parallel::ensureMpi() starts if nothing has) and finalised at exit, before MPI.
//     PETSc's errors become mps::Error with PETSc's message, its own printing and signal
//     handlers are kept out of the way. A build configured with -DMPS_MPI=OFF has no PETSc:
//     there `solver PETSc;` is an error that says so.
//
// Usage (system/mpsSolution)
//     pressure
//     {
//         solver          PETSc;
//         preconditioner  twoLevel;   // twoLevel (CG) | BoomerAMG | GAMG | jacobi | none
//         tolerance       1e-6;
//         maxIter         1000;
//     }

#include "numerics/pressure/DistributedTwoLevel.hpp"
#include "numerics/pressure/PressureSolver.hpp"

#include <cstdint>
#include <string>

namespace mps::numerics {

class PetscSolver final : public PressureSolver {
public:
    enum class Preconditioner { boomerAMG, gamg, jacobi, none, twoLevel };

    // The `preconditioner` of the `pressure` dictionary (when absent twoLevel for CG,
    // BoomerAMG for BiCGSTAB); an unknown name is an Error at its line naming the valid
    // ones. CG when symmetricMatrix, else BiCGSTAB.
    PetscSolver(const Dictionary& pressure, const PressureSolverSettings& settings, bool symmetricMatrix);

    // The whole system on this process alone (MPI_COMM_SELF).
    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) override;
    // One matrix over the partition's communicator; every process calls it together.
    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x,
                      const UnknownPartition& partition) override;
    bool distributed() const override { return true; }
    std::string description() const override { return description_; }

private:
    // globalIndex null: the local unknowns are the global ones (one process).
    SolveResult solve(const parallel::Communicator& communicator, const SparseMatrix& A, const DenseVector& b,
                      DenseVector& x, std::size_t ownedRows, std::int64_t globalRows,
                      const std::int64_t* globalIndex, std::size_t localUnknowns);

    PressureSolverSettings settings_;
    bool symmetric_;
    Preconditioner preconditioner_;
    std::string description_;
    DistributedTwoLevel twoLevel_;
};

} // namespace mps::numerics
