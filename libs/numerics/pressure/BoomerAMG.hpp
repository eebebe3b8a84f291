#pragma once
// Description
//     hypre's BoomerAMG, one V-cycle an application, as the preconditioner of the conjugate
//     gradients (PCG) pressure solve: algebraic multigrid, whose iteration count hardly
//     grows with the particle count where the diagonal preconditioner's grows with the
//     square root of it. The hierarchy is built afresh every solve: the free surface
//     changes the set of unknowns from step to step, and a hierarchy kept from the step
//     before made the solve need 90 iterations where a fresh one needed 10 (7200-particle
//     dam break, docs/solver.md).
//
//     Debian's hypre runs on MPI, so the first BoomerAMG initialises MPI for this one
//     process if nothing has (parallel::ensureMpi(); no mpirun needed) and the process
//     finalises it at exit, after hypre; a run that selects neither BoomerAMG nor PETSc nor
//     -parallel never touches MPI.
//
// Usage: `preconditioner BoomerAMG;` with the PCG solver; its settings:
//     pressure/BoomerAMGSettings.hpp.

#include "numerics/pressure/ConjugateGradient.hpp"

#include <memory>

namespace mps::numerics {

// One V-cycle of a hierarchy of M = -A, built anew by every setUp.
class BoomerAMGPreconditioner final : public PCGPreconditioner {
public:
    explicit BoomerAMGPreconditioner(const PressureSolverSettings& settings);
    ~BoomerAMGPreconditioner() override;
    BoomerAMGPreconditioner(const BoomerAMGPreconditioner&) = delete;
    BoomerAMGPreconditioner& operator=(const BoomerAMGPreconditioner&) = delete;

    bool setUp(const SparseMatrix& A) override;
    // One V-cycle on r from a zero guess.
    void apply(const DenseVector& r, DenseVector& z) const override;

private:
    struct Hierarchy;
    BoomerAMGSettings settings_;
    std::unique_ptr<Hierarchy> hierarchy_;
};

} // namespace mps::numerics
