#include "numerics/pressure/PressureSolver.hpp"

#include "numerics/Parallel.hpp"
#include "numerics/pressure/ConjugateGradient.hpp"
#ifdef MPS_HAVE_PETSC
#include "numerics/pressure/PetscSolver.hpp"
#endif

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/KLUSupport>
#include <Eigen/UmfPackSupport>

#include <type_traits>

namespace mps::numerics {

namespace {

using ColumnMatrix = Eigen::SparseMatrix<scalar, Eigen::ColMajor, int>;

// Eigen's BiCGSTAB, warm-started.
template <class Preconditioner> class BiCGSTAB final : public PressureSolver {
public:
    BiCGSTAB(const PressureSolverSettings& settings, std::string description) : description_(std::move(description))
    {
        solver_.setTolerance(settings.tolerance);
        solver_.setMaxIterations(settings.maxIter);
        if constexpr (std::is_same_v<Preconditioner, Eigen::IncompleteLUT<scalar, int>>) {
            solver_.preconditioner().setDroptol(settings.dropTolerance);
            solver_.preconditioner().setFillfactor(settings.fillFactor);
        }
    }

    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) override
    {
        // Eigen runs its sparse products on OpenMP threads; below the threshold the
        // barriers cost more than they save (measured on the 7200-particle dam break on two
        // shared cores: the solve took 17x longer on two threads than on one).
        Eigen::setNbThreads(A.rows() >= parallelThreshold ? 0 : 1);
        solver_.compute(A);
        if (solver_.info() != Eigen::Success || solver_.preconditioner().info() != Eigen::Success) {
            return {0, relativeResidual(A, b, x), false};
        }
        x = solver_.solveWithGuess(b, x);
        const scalar residual = relativeResidual(A, b, x);
        return {static_cast<int>(solver_.iterations()), residual,
                solver_.info() == Eigen::Success && x.allFinite()};
    }

    std::string description() const override { return description_; }

private:
    std::string description_;
    Eigen::BiCGSTAB<SparseMatrix, Preconditioner> solver_;
};

// Conjugate gradients (pressure/ConjugateGradient.hpp), for the symmetric matrix only.
class ConjugateGradientSolver final : public PressureSolver {
public:
    ConjugateGradientSolver(const PressureSolverSettings& settings, std::string description,
                            std::unique_ptr<PCGPreconditioner> preconditioner)
        : settings_(settings), description_(std::move(description)), preconditioner_(std::move(preconditioner))
    {
    }

    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) override
    {
        if (!preconditioner_->setUp(A)) {
            return {0, relativeResidual(A, b, x), false};
        }
        const SolveResult result = conjugateGradient(A, b, x, *preconditioner_, settings_.tolerance, settings_.maxIter);
        const scalar residual = relativeResidual(A, b, x);
        return {result.iterations, residual, result.converged};
    }

    bool needsSymmetricMatrix() const override { return true; }
    std::string description() const override { return description_; }

private:
    PressureSolverSettings settings_;
    std::string description_;
    std::unique_ptr<PCGPreconditioner> preconditioner_;
};

template <class Factorisation, bool Negate> class DirectSolver final : public PressureSolver {
public:
    DirectSolver(const PressureSolverSettings&, std::string description) : description_(std::move(description)) {}

    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) override
    {
        // Cholesky needs a positive definite matrix; the pressure matrix is negative definite.
        ColumnMatrix column = Negate ? ColumnMatrix(-A) : ColumnMatrix(A);
        column.makeCompressed();
        factorisation_.compute(column);
        if (factorisation_.info() != Eigen::Success) {
            return {1, relativeResidual(A, b, x), false};
        }
        x = Negate ? DenseVector(factorisation_.solve(DenseVector(-b))) : DenseVector(factorisation_.solve(b));
        const scalar residual = relativeResidual(A, b, x);
        return {1, residual, factorisation_.info() == Eigen::Success && x.allFinite()};
    }

    bool needsSymmetricMatrix() const override { return Negate; }
    std::string description() const override { return description_; }

private:
    std::string description_;
    Factorisation factorisation_;
};

using Constructor = PressureSolver::Constructor;

const Selector<Constructor::Function>& bicgstabPreconditioners()
{
    static const Selector<Constructor::Function> table("BiCGSTAB preconditioner", {
        {"none", Constructor::of<BiCGSTAB<Eigen::IdentityPreconditioner>>},
        {"diagonal", Constructor::of<BiCGSTAB<Eigen::DiagonalPreconditioner<scalar>>>},
        {"ILUT", Constructor::of<BiCGSTAB<Eigen::IncompleteLUT<scalar, int>>>},
    });
    return table;
}

// A solver: BiCGSTAB with the preconditioners it takes, conjugate gradients (whose
// preconditioners PCGPreconditioner::New selects), a direct factorisation, or PETSc's
// Krylov solvers (which select their own preconditioners and Krylov method).
struct SolverType {
    const Selector<Constructor::Function>* preconditioners = nullptr;
    bool conjugateGradient = false;
    Constructor::Function direct = nullptr;
    bool petsc = false;
};

const Selector<SolverType>& solverTypes()
{
    static const Selector<SolverType> table("pressure solver", {
        {"BiCGSTAB", {&bicgstabPreconditioners(), false, nullptr}},
        {"PCG", {nullptr, true, nullptr}},
        {"UMFPACK", {nullptr, false, Constructor::of<DirectSolver<Eigen::UmfPackLU<ColumnMatrix>, false>>}},
        {"KLU", {nullptr, false, Constructor::of<DirectSolver<Eigen::KLU<ColumnMatrix>, false>>}},
        {"CHOLMOD", {nullptr, false, Constructor::of<DirectSolver<Eigen::CholmodSupernodalLLT<ColumnMatrix>, true>>}},
#ifdef MPS_HAVE_PETSC
        {"PETSc", {nullptr, false, nullptr, true}},
#endif
    });
    return table;
}

} // namespace

PressureSolverSettings PressureSolverSettings::read(const Dictionary& dict)
{
    std::vector<std::string> keywords{"solver", "preconditioner", "dropTolerance", "fillFactor", "tolerance",
                                      "maxIter", "maxFailures", "aggregateDepth"};
    keywords.insert(keywords.end(), std::begin(boomerAMGKeywords), std::end(boomerAMGKeywords));
    dict.checkKeywords(keywords);
    PressureSolverSettings s;
    s.dropTolerance = dict.getOrDefault<scalar>("dropTolerance", s.dropTolerance);
    s.fillFactor = dict.getOrDefault<int>("fillFactor", s.fillFactor);
    s.tolerance = dict.getOrDefault<scalar>("tolerance", s.tolerance);
    if (!(s.tolerance > 0 && s.tolerance < 1)) {
        throw dict.error("tolerance", "tolerance must lie between 0 and 1 (a relative "
                                      "residual), not " + std::to_string(s.tolerance));
    }
    s.maxIter = dict.getOrDefault<int>("maxIter", s.maxIter);
    if (s.maxIter < 1) {
        throw dict.error("maxIter", "maxIter must be at least 1");
    }
    s.maxFailures = dict.getOrDefault<int>("maxFailures", s.maxFailures);
    if (s.maxFailures < 1) {
        throw dict.error("maxFailures", "maxFailures must be at least 1");
    }
    s.aggregateDepth = dict.getOrDefault<int>("aggregateDepth", s.aggregateDepth);
    if (s.aggregateDepth < 1) {
        throw dict.error("aggregateDepth", "aggregateDepth must be at least 1");
    }
    s.boomerAMG = BoomerAMGSettings::read(dict);
    return s;
}

std::unique_ptr<PressureSolver> PressureSolver::New(const Dictionary& dict, const PressureSolverSettings& settings,
                                                    bool symmetricMatrix, bool distributed)
{
    const char* defaultSolver = distributed ? "PETSc" : symmetricMatrix ? "PCG" : "BiCGSTAB";
#ifndef MPS_HAVE_PETSC
    if (dict.getOrDefault<std::string>("solver", "") == "PETSc") {
        throw dict.error("solver", "solver PETSc: this build has no PETSc (configured with -DMPS_MPI=OFF); "
                                   "use PCG, or build with -DMPS_MPI=ON");
    }
#endif
    const SolverType& type = solverTypes().select(dict, "solver", defaultSolver);
    const std::string solver = dict.getOrDefault<std::string>("solver", defaultSolver);
    if (type.direct) {
        return type.direct(settings, solver);
    }
#ifdef MPS_HAVE_PETSC
    if (type.petsc) {
        return std::make_unique<PetscSolver>(dict, settings, symmetricMatrix);
    }
#endif
    const std::string preconditioner =
        dict.getOrDefault<std::string>("preconditioner", type.conjugateGradient ? "twoLevel" : "diagonal");
    const std::string description = solver + " (" + preconditioner + ")";
    if (type.conjugateGradient) {
        return std::make_unique<ConjugateGradientSolver>(settings, description, PCGPreconditioner::New(dict, settings));
    }
    return type.preconditioners->select(dict, "preconditioner", "diagonal")(settings, description);
}

SolveResult PressureSolver::solve(const SparseMatrix&, const DenseVector&, DenseVector&, const UnknownPartition&)
{
    throw Error("pressure solver " + description() + " runs on one process only");
}

scalar relativeResidual(const SparseMatrix& A, const DenseVector& b, const DenseVector& x)
{
    const scalar bNorm = b.norm();
    const scalar rNorm = (b - A * x).norm();
    return bNorm > 0 ? rNorm / bNorm : rNorm;
}

} // namespace mps::numerics
