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
//     process (no mpirun needed) and the process finalises it at exit; a run that does not
//     select BoomerAMG never touches MPI.
//
// Usage (system/mpsSolution, with the PCG solver)
//     preconditioner  BoomerAMG;
//     coarsening      PMIS;           // PMIS | HMIS | Falgout
//     strongThreshold 0.5;            // hypre's theta: a coupling is strong above it
//     aggressiveLevels 1;             // levels coarsened aggressively (cheaper set-up)
//     interpolationElements 2;        // at most this many interpolation weights a row
//     smoother        l1GaussSeidel;  // l1GaussSeidel | GaussSeidel | l1Jacobi | Chebyshev
//     smootherSweeps  1;

#include "core/Dictionary.hpp"
#include "core/Types.hpp"

#include <Eigen/SparseCore>

#include <memory>

namespace mps::numerics {

struct BoomerAMGSettings {
    int coarsening = 8;     // hypre's CoarsenType: 8 PMIS
    scalar strongThreshold = 0.5;
    int aggressiveLevels = 1;
    int interpolationElements = 2;
    int smoother = 8;       // hypre's RelaxType: 8 l1-scaled hybrid symmetric Gauss-Seidel
    int smootherSweeps = 1;

    // Reads and checks the keywords above from the `pressure` dictionary.
    static BoomerAMGSettings read(const Dictionary& pressure);
};

// The keywords BoomerAMGSettings::read takes.
inline constexpr const char* boomerAMGKeywords[] = {"coarsening", "strongThreshold", "aggressiveLevels",
                                                    "interpolationElements", "smoother", "smootherSweeps"};

// Eigen's preconditioner interface (compute, solve, info) around a hypre hierarchy. The
// matrix must be symmetric positive definite, as conjugate gradients need it anyway.
class BoomerAMGPreconditioner {
public:
    using Scalar = scalar;
    using RealScalar = scalar;
    using StorageIndex = int;
    enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

    BoomerAMGPreconditioner();
    template <class Matrix> explicit BoomerAMGPreconditioner(const Matrix& A) : BoomerAMGPreconditioner()
    {
        compute(A);
    }
    ~BoomerAMGPreconditioner();
    BoomerAMGPreconditioner(const BoomerAMGPreconditioner&) = delete;
    BoomerAMGPreconditioner& operator=(const BoomerAMGPreconditioner&) = delete;

    void configure(const BoomerAMGSettings& settings) { settings_ = settings; }

    template <class Matrix> BoomerAMGPreconditioner& analyzePattern(const Matrix&) { return *this; }
    template <class Matrix> BoomerAMGPreconditioner& factorize(const Matrix& A) { return compute(A); }
    template <class Matrix> BoomerAMGPreconditioner& compute(const Matrix& A)
    {
        const Eigen::SparseMatrix<scalar, Eigen::RowMajor, int> rows(A);
        setUp(rows);
        return *this;
    }

    // One V-cycle on r from a zero guess.
    template <class Vector> Eigen::VectorXd solve(const Vector& r) const
    {
        Eigen::VectorXd z(r.size());
        apply(Eigen::VectorXd(r), z);
        return z;
    }

    Eigen::ComputationInfo info() const { return ready_ ? Eigen::Success : Eigen::NumericalIssue; }

private:
    void setUp(const Eigen::SparseMatrix<scalar, Eigen::RowMajor, int>& A);
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

    struct Hierarchy;
    BoomerAMGSettings settings_;
    std::unique_ptr<Hierarchy> hierarchy_;
    bool ready_ = false;
};

} // namespace mps::numerics
