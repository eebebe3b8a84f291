#pragma once
// Description
//     Linear solvers for the pressure Poisson equation, selected in system/mpsSolution.
//     Iterative solves start from the last pressure (warm start).
//       BiCGSTAB  Eigen's stabilised bi-conjugate gradients, for the non-symmetric matrix
//                 the Neumann walls give; preconditioner none | diagonal | ILUT
//                 (Eigen's IncompleteLUT, with dropTolerance and fillFactor)
//       PCG       conjugate gradients on -A (pressure/ConjugateGradient.hpp), only for a
//                 symmetric matrix (`wallBoundary dummyParticles;`); preconditioner none | diagonal |
//                 incompleteCholesky | BoomerAMG (hypre's algebraic multigrid,
//                 pressure/BoomerAMG.hpp, its settings in BoomerAMGSettings.hpp). One matrix product an
//                 iteration against BiCGSTAB's two: on the 7200-particle dam break the
//                 diagonal PCG solve takes 0.7 of BiCGSTAB's time (benchmarkDamBreak
//                 dummyWalls dummyWallsPCG), the incomplete Cholesky one 1.4 (its
//                 factorisation, every step, costs more than the iterations it saves)
//       UMFPACK   SuiteSparse's multifrontal LU (direct, any matrix)
//       KLU       SuiteSparse's sparse LU for circuit-like matrices (direct, any matrix)
//       CHOLMOD   SuiteSparse's supernodal Cholesky of -A: only for a symmetric matrix,
//                 i.e. `wallBoundary dummyParticles;`
//       PETSc     PETSc's conjugate gradients on -A for a symmetric matrix, BiCGSTAB
//                 otherwise (pressure/PetscSolver.hpp); preconditioner BoomerAMG (hypre's,
//                 through PETSc) | GAMG | jacobi | none. The one solver that also runs
//                 distributed over the processes of a parallel run (distributed()); not in
//                 a build configured with -DMPS_MPI=OFF
//     The residual reported is |b - A x| / |b| (|A x| when b = 0). A solve that stops above
//     the tolerance is reported as not converged; the caller decides what that means.
//
// Usage (system/mpsSolution)
//     pressure
//     {
//         solver          PCG;        // BiCGSTAB | PCG | UMFPACK | KLU | CHOLMOD | PETSc
//         preconditioner  twoLevel;   // none | diagonal | ILUT (BiCGSTAB) | incompleteCholesky, BoomerAMG, twoLevel (PCG)
//                                     // | BoomerAMG, GAMG, jacobi, none (PETSc)
//         dropTolerance   1e-4;       // ILUT only
//         fillFactor      10;         // ILUT only
//         tolerance       1e-6;
//         maxIter         1000;
//         maxFailures     10;         // non-converged solves in a row before giving up
//     }

#include "core/Dictionary.hpp"
#include "core/Selector.hpp"
#include "numerics/pressure/BoomerAMGSettings.hpp"
#include "core/Types.hpp"

#include <Eigen/SparseCore>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mps::parallel {
class Communicator;
}

namespace mps::numerics {

using SparseMatrix = Eigen::SparseMatrix<scalar, Eigen::RowMajor, int>;
using DenseVector = Eigen::VectorXd;

// The numbers of the `pressure` sub-dictionary of system/mpsSolution.
struct PressureSolverSettings {
    scalar dropTolerance = 1e-4;
    int fillFactor = 10;
    scalar tolerance = 1e-6;
    int maxIter = 1000;
    int maxFailures = 10;
    int aggregateDepth = 2;  // twoLevel: neighbour hops from an aggregate's seed
    BoomerAMGSettings boomerAMG;

    // Reads and checks the `pressure` dictionary (solver and preconditioner: New()).
    static PressureSolverSettings read(const Dictionary& pressure);
};

struct SolveResult {
    int iterations = 0;
    scalar residual = 0;
    bool converged = false;
};

// The share of a pressure system that one process of a parallel run holds. Its local
// unknowns [0, ownedRows) are the rows it owns; the others are halo copies of unknowns other
// processes own, columns only. globalIndex gives each local unknown's row in the whole
// system (-1: not an unknown where it is owned, so its column is dropped: p = 0 there).
// The owned rows of all processes, in rank order, number the whole system's rows.
struct UnknownPartition {
    const parallel::Communicator* communicator = nullptr;
    std::size_t ownedRows = 0;
    std::int64_t globalRows = 0;
    std::vector<std::int64_t> globalIndex;
};

class PressureSolver {
public:
    virtual ~PressureSolver() = default;

    // Solves A x = b; x holds the initial guess on entry.
    virtual SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) = 0;
    // Solves the whole system of which this process holds `partition`: the rows
    // [0, ownedRows) of A, b and x are its own (x the initial guess on entry, the
    // solution on return), the other rows are ignored. Every process calls it together;
    // the result (iterations, residual over the whole system) is the same on each. Only
    // solvers that run on several processes implement it (distributed()).
    virtual SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x,
                              const UnknownPartition& partition);
    virtual bool distributed() const { return false; }
    // True when the method is only valid for a symmetric matrix.
    virtual bool needsSymmetricMatrix() const { return false; }
    // "BiCGSTAB (diagonal)", "UMFPACK", ...: for the log.
    virtual std::string description() const = 0;

    // The `solver` of the `pressure` dictionary and, for a Krylov solver, its
    // `preconditioner`. By default PCG with the two-level preconditioner for a symmetric
    // matrix (the standard walls'), else BiCGSTAB with the diagonal, and PETSc for a system
    // `distributed` over processes; an unknown name, or a preconditioner of the other
    // Krylov solver, is an Error naming the valid ones.
    static std::unique_ptr<PressureSolver> New(const Dictionary& pressure, const PressureSolverSettings& settings,
                                               bool symmetricMatrix = true, bool distributed = false);
    // Constructors take the settings and the description for the log.
    using Constructor = Factory<PressureSolver, const PressureSolverSettings&, std::string>;
};

// |b - A x| / |b|, or |A x| when b is zero.
scalar relativeResidual(const SparseMatrix& A, const DenseVector& b, const DenseVector& x);

} // namespace mps::numerics
