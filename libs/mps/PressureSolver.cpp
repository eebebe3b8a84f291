#include "mps/PressureSolver.hpp"

#include "mps/Parallel.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/KLUSupport>
#include <Eigen/UmfPackSupport>

#include <algorithm>

namespace mps {

namespace {

using ColumnMatrix = Eigen::SparseMatrix<scalar, Eigen::ColMajor, int>;

std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const auto& n : names) {
        text += (text.empty() ? "" : " ") + n;
    }
    return text;
}

template <class Preconditioner> class BiCGSTABSolver final : public PressureSolver {
public:
    BiCGSTABSolver(const PressureSolverSettings& settings, std::string preconditionerName)
        : preconditionerName_(std::move(preconditionerName))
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
        if (solver_.info() != Eigen::Success) {
            return {0, relativeResidual(A, b, x), false};
        }
        x = solver_.solveWithGuess(b, x);
        const scalar residual = relativeResidual(A, b, x);
        return {static_cast<int>(solver_.iterations()), residual,
                solver_.info() == Eigen::Success && x.allFinite()};
    }

    std::string description() const override { return "BiCGSTAB (" + preconditionerName_ + ")"; }

private:
    std::string preconditionerName_;
    Eigen::BiCGSTAB<SparseMatrix, Preconditioner> solver_;
};

// Conjugate gradients on -A, which is symmetric positive definite when A is symmetric.
template <class Preconditioner> class ConjugateGradientSolver final : public PressureSolver {
public:
    ConjugateGradientSolver(const PressureSolverSettings& settings, std::string preconditionerName)
        : preconditionerName_(std::move(preconditionerName))
    {
        solver_.setTolerance(settings.tolerance);
        solver_.setMaxIterations(settings.maxIter);
    }

    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) override
    {
        Eigen::setNbThreads(A.rows() >= parallelThreshold ? 0 : 1);  // as BiCGSTAB
        negated_ = -A;
        solver_.compute(negated_);
        if (solver_.info() != Eigen::Success) {
            return {0, relativeResidual(A, b, x), false};
        }
        x = solver_.solveWithGuess(DenseVector(-b), x);
        const scalar residual = relativeResidual(A, b, x);
        return {static_cast<int>(solver_.iterations()), residual,
                solver_.info() == Eigen::Success && x.allFinite()};
    }

    bool needsSymmetricMatrix() const override { return true; }
    std::string description() const override { return "PCG (" + preconditionerName_ + ")"; }

private:
    std::string preconditionerName_;
    SparseMatrix negated_;
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner> solver_;
};

template <class Factorisation> class DirectSolver final : public PressureSolver {
public:
    DirectSolver(std::string name, bool negate) : name_(std::move(name)), negate_(negate)
    {
    }

    SolveResult solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x) override
    {
        // Cholesky needs a positive definite matrix; the pressure matrix is negative definite.
        ColumnMatrix column = negate_ ? ColumnMatrix(-A) : ColumnMatrix(A);
        column.makeCompressed();
        factorisation_.compute(column);
        if (factorisation_.info() != Eigen::Success) {
            return {1, relativeResidual(A, b, x), false};
        }
        x = negate_ ? DenseVector(factorisation_.solve(DenseVector(-b)))
                    : DenseVector(factorisation_.solve(b));
        const scalar residual = relativeResidual(A, b, x);
        return {1, residual, factorisation_.info() == Eigen::Success && x.allFinite()};
    }

    bool needsSymmetricMatrix() const override { return negate_; }
    std::string description() const override { return name_; }

private:
    std::string name_;
    bool negate_;
    Factorisation factorisation_;
};

} // namespace

PressureSolverSettings PressureSolverSettings::read(const Dictionary& mpsSolution)
{
    const Dictionary& dict = mpsSolution.subDict("pressure");
    dict.checkKeywords({"solver", "preconditioner", "dropTolerance", "fillFactor", "tolerance",
                        "maxIter", "maxFailures"});
    PressureSolverSettings s;
    s.solver = dict.getOrDefault<std::string>("solver", s.solver);
    const auto valid = PressureSolver::names();
    if (std::find(valid.begin(), valid.end(), s.solver) == valid.end()) {
        throw dict.error("solver", "unknown pressure solver '" + s.solver +
                                       "'; valid solvers: " + joined(valid));
    }
    s.preconditioner =
        dict.getWord("preconditioner", {"none", "diagonal", "ILUT", "incompleteCholesky"}, "diagonal");
    const bool cholesky = s.preconditioner == "incompleteCholesky";
    if ((s.solver == "PCG" && s.preconditioner == "ILUT") || (s.solver == "BiCGSTAB" && cholesky)) {
        throw dict.error("preconditioner", "preconditioner " + s.preconditioner + " does not go with solver " +
                                               s.solver + " (BiCGSTAB: none diagonal ILUT; PCG: none "
                                               "diagonal incompleteCholesky)");
    }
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
    return s;
}

std::vector<std::string> PressureSolver::names()
{
    return {"BiCGSTAB", "PCG", "UMFPACK", "KLU", "CHOLMOD"};
}

std::unique_ptr<PressureSolver> PressureSolver::New(const PressureSolverSettings& settings)
{
    if (settings.solver == "BiCGSTAB") {
        if (settings.preconditioner == "none") {
            return std::make_unique<BiCGSTABSolver<Eigen::IdentityPreconditioner>>(settings, "none");
        }
        if (settings.preconditioner == "ILUT") {
            return std::make_unique<BiCGSTABSolver<Eigen::IncompleteLUT<scalar, int>>>(settings,
                                                                                     "ILUT");
        }
        return std::make_unique<BiCGSTABSolver<Eigen::DiagonalPreconditioner<scalar>>>(settings,
                                                                                     "diagonal");
    }
    if (settings.solver == "PCG") {
        if (settings.preconditioner == "none") {
            return std::make_unique<ConjugateGradientSolver<Eigen::IdentityPreconditioner>>(settings, "none");
        }
        if (settings.preconditioner == "incompleteCholesky") {
            return std::make_unique<ConjugateGradientSolver<Eigen::IncompleteCholesky<scalar>>>(
                settings, "incompleteCholesky");
        }
        return std::make_unique<ConjugateGradientSolver<Eigen::DiagonalPreconditioner<scalar>>>(settings,
                                                                                              "diagonal");
    }
    if (settings.solver == "UMFPACK") {
        return std::make_unique<DirectSolver<Eigen::UmfPackLU<ColumnMatrix>>>("UMFPACK", false);
    }
    if (settings.solver == "KLU") {
        return std::make_unique<DirectSolver<Eigen::KLU<ColumnMatrix>>>("KLU", false);
    }
    if (settings.solver == "CHOLMOD") {
        return std::make_unique<DirectSolver<Eigen::CholmodSupernodalLLT<ColumnMatrix>>>("CHOLMOD", true);
    }
    throw Error("unknown pressure solver '" + settings.solver + "'; valid solvers: " +
                joined(names()));
}

scalar relativeResidual(const SparseMatrix& A, const DenseVector& b, const DenseVector& x)
{
    const scalar bNorm = b.norm();
    const scalar rNorm = (b - A * x).norm();
    return bNorm > 0 ? rNorm / bNorm : rNorm;
}

} // namespace mps
