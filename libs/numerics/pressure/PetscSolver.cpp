#include "numerics/pressure/PetscSolver.hpp"

#include "core/Error.hpp"
#include "core/Selector.hpp"
#include "numerics/pressure/DistributedTwoLevel.hpp"
#include "parallel/Communicator.hpp"

#include <HYPRE_utilities.h>
#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mps::numerics {

namespace {

// Where PETSc's error arose and what it said: PETSc hands the message to the error handler
// only, and unwinds with bare error codes.
std::string& petscErrorMessage()
{
    static std::string message;
    return message;
}

// Prints nothing (PETSc's default prints a traceback on every rank) and keeps the first
// message of an error for check().
PetscErrorCode keepErrorMessage(MPI_Comm, int, const char* function, const char*, PetscErrorCode code,
                                PetscErrorType type, const char* message, void*)
{
    if (type == PETSC_ERROR_INITIAL) {
        petscErrorMessage() = std::string(message ? message : "") + " (in " + (function ? function : "PETSc") + ")";
    }
    return code;
}

// A PETSc error code as an Error: the call, PETSc's text for the code and its message.
void check(PetscErrorCode code, const char* call)
{
    if (code == 0) {
        return;
    }
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    std::string message = std::string("PETSc: ") + call + " failed: " +
                          (text ? std::string(text) : "error code " + std::to_string(code));
    if (!petscErrorMessage().empty()) {
        message += ": " + petscErrorMessage();
        petscErrorMessage().clear();
    }
    throw Error(message);
}

// PETSc for this process, from the first PETSc solver to exit. A function-local static
// constructed after parallel::ensureMpi()'s session, so destroyed (PetscFinalize) before MPI
// is finalised. PETSc is initialised and finalised here only when nothing else has.
class PetscSession {
public:
    PetscSession()
    {
        PetscBool initialised = PETSC_FALSE;
        check(PetscInitialized(&initialised), "PetscInitialized");
        if (!initialised) {
            // PETSc's signal handlers would turn a crash, or the tools' and the test framework's
            // own handling of signals, into PETSc's message and an MPI_Abort.
            check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "PetscOptionsSetValue");
            check(PetscInitializeNoArguments(), "PetscInitializeNoArguments");
            owns_ = true;
        }
        check(PetscPushErrorHandler(keepErrorMessage, nullptr), "PetscPushErrorHandler");
    }
    ~PetscSession()
    {
        PetscBool finalised = PETSC_FALSE;
        PetscFinalized(&finalised);
        if (finalised) {
            return;
        }
        if (owns_) {
            PetscFinalize();
        } else {
            PetscPopErrorHandler();
        }
    }
    PetscSession(const PetscSession&) = delete;
    PetscSession& operator=(const PetscSession&) = delete;

private:
    bool owns_ = false;
};

void startPetsc()
{
    parallel::ensureMpi();
    static const PetscSession session;
}

// A PETSc object destroyed with the scope (not after PetscFinalize: a solver kept to exit).
template <class T, PetscErrorCode (*Destroy)(T*)> class Owned {
public:
    Owned() = default;
    ~Owned()
    {
        PetscBool finalised = PETSC_FALSE;
        PetscFinalized(&finalised);
        if (object_ && !finalised) {
            Destroy(&object_);
        }
    }
    Owned(const Owned&) = delete;
    Owned& operator=(const Owned&) = delete;

    // For PETSc's create functions.
    T* out() { return &object_; }
    operator T() const { return object_; }

private:
    T object_ = nullptr;
};

using OwnedMat = Owned<Mat, MatDestroy>;
using OwnedVec = Owned<Vec, VecDestroy>;
using OwnedKsp = Owned<KSP, KSPDestroy>;
using OwnedOptions = Owned<PetscOptions, PetscOptionsDestroy>;

using Preconditioner = PetscSolver::Preconditioner;

const Selector<Preconditioner>& preconditioners()
{
    static const Selector<Preconditioner> table("PETSc preconditioner", {
        {"BoomerAMG", Preconditioner::boomerAMG},
        {"GAMG", Preconditioner::gamg},
        {"jacobi", Preconditioner::jacobi},
        {"none", Preconditioner::none},
        {"twoLevel", Preconditioner::twoLevel},
    });
    return table;
}

// PETSc's names of hypre's coarsening and relaxation numbers (BoomerAMGSettings keeps hypre's).
const char* coarseningName(int hypreType)
{
    switch (hypreType) {
    case 6: return "Falgout";
    case 8: return "PMIS";
    case 10: return "HMIS";
    default: throw std::logic_error("no PETSc name for BoomerAMG coarsening " + std::to_string(hypreType));
    }
}

const char* smootherName(int hypreType)
{
    switch (hypreType) {
    case 6: return "symmetric-SOR/Jacobi";
    case 8: return "l1scaled-SOR/Jacobi";
    case 16: return "Chebyshev";
    case 18: return "l1scaled-Jacobi";
    default: throw std::logic_error("no PETSc name for BoomerAMG smoother " + std::to_string(hypreType));
    }
}

// PCHYPRE takes BoomerAMG's parameters from the options database only; these go into a
// database of the solve's own, so that nothing else (PETSC_OPTIONS, another solver) changes them.
void setBoomerAMGOptions(PetscOptions options, const BoomerAMGSettings& s)
{
    const auto set = [&](const char* name, const std::string& value) {
        check(PetscOptionsSetValue(options, name, value.c_str()), "PetscOptionsSetValue");
    };
    std::ostringstream threshold;
    threshold.precision(17);
    threshold << s.strongThreshold;
    set("-pc_hypre_boomeramg_coarsen_type", coarseningName(s.coarsening));
    set("-pc_hypre_boomeramg_strong_threshold", threshold.str());
    set("-pc_hypre_boomeramg_agg_nl", std::to_string(s.aggressiveLevels));
    set("-pc_hypre_boomeramg_interp_type", "ext+i");  // the interpolation PMIS and HMIS need, as ours
    set("-pc_hypre_boomeramg_P_max", std::to_string(s.interpolationElements));
    set("-pc_hypre_boomeramg_relax_type_all", smootherName(s.smoother));
    set("-pc_hypre_boomeramg_grid_sweeps_all", std::to_string(s.smootherSweeps));
}

const MPI_Comm& mpiComm(const parallel::Communicator& communicator)
{
    return *static_cast<const MPI_Comm*>(communicator.mpiHandle());
}

// PCSHELL's application of the two-level preconditioner: PETSc's vectors hold this
// process's rows in global order, the preconditioner its unknowns in local order.
struct TwoLevelShell {
    const DistributedTwoLevel* preconditioner = nullptr;
    std::vector<PetscInt> petscIndex;  // per own local unknown: its place in PETSc's vectors
    std::vector<scalar> r, z;
};

PetscErrorCode applyTwoLevel(PC pc, Vec in, Vec out)
{
    TwoLevelShell* shell = nullptr;
    PetscErrorCode code = PCShellGetContext(pc, &shell);
    if (code) {
        return code;
    }
    const PetscScalar* r = nullptr;
    PetscScalar* z = nullptr;
    if ((code = VecGetArrayRead(in, &r)) || (code = VecGetArray(out, &z))) {
        return code;
    }
    for (std::size_t i = 0; i < shell->petscIndex.size(); ++i) {
        shell->r[i] = r[shell->petscIndex[i]];
    }
    shell->preconditioner->apply(shell->r.data(), shell->z.data());
    for (std::size_t i = 0; i < shell->petscIndex.size(); ++i) {
        z[shell->petscIndex[i]] = shell->z[i];
    }
    if ((code = VecRestoreArrayRead(in, &r)) || (code = VecRestoreArray(out, &z))) {
        return code;
    }
    return 0;
}

// Every process throws when one finds its share inconsistent: a process that threw alone
// would leave the others waiting in the solve's collective calls.
void checkTogether(const parallel::Communicator& communicator, const std::string& problem)
{
    if (communicator.any(!problem.empty())) {
        throw Error("PETSc pressure solve: " +
                    (problem.empty() ? std::string("the share of another process is inconsistent") : problem));
    }
}

} // namespace

PetscSolver::PetscSolver(const Dictionary& pressure, const PressureSolverSettings& settings, bool symmetricMatrix)
    : settings_(settings), symmetric_(symmetricMatrix),
      // Two levels for conjugate gradients: the fastest on the few processes measured
      // (docs/parallel.md, "Cost"); BoomerAMG for BiCGSTAB, and where many processes share
      // the coarse problem.
      preconditioner_(preconditioners().select(pressure, "preconditioner", symmetricMatrix ? "twoLevel" : "BoomerAMG")),
      twoLevel_(settings.aggregateDepth)
{
    description_ = std::string("PETSc ") + (symmetric_ ? "CG" : "BiCGSTAB") + " (" +
                   preconditioners().nameOf(preconditioner_) + ")";
    startPetsc();
}

SolveResult PetscSolver::solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x)
{
    const auto n = static_cast<std::size_t>(A.rows());
    return solve(parallel::Communicator::self(), A, b, x, n, static_cast<std::int64_t>(n), nullptr, n);
}

SolveResult PetscSolver::solve(const SparseMatrix& A, const DenseVector& b, DenseVector& x,
                               const UnknownPartition& partition)
{
    if (!partition.communicator) {
        throw Error("PETSc pressure solve: the partition has no communicator");
    }
    return solve(*partition.communicator, A, b, x, partition.ownedRows, partition.globalRows,
                 partition.globalIndex.data(), partition.globalIndex.size());
}

SolveResult PetscSolver::solve(const parallel::Communicator& communicator, const SparseMatrix& A,
                               const DenseVector& b, DenseVector& x, std::size_t ownedRows, std::int64_t globalRows,
                               const std::int64_t* globalIndex, std::size_t localUnknowns)
{
    const auto owned = static_cast<Eigen::Index>(ownedRows);
    // This process's rows are the block after the lower ranks' (UnknownPartition).
    const std::vector<std::int64_t> counts = communicator.allGather(static_cast<std::int64_t>(ownedRows));
    const std::int64_t first = std::accumulate(counts.begin(), counts.begin() + communicator.rank(), std::int64_t{0});
    const std::int64_t total = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
    const std::int64_t last = first + static_cast<std::int64_t>(ownedRows);
    {
        std::ostringstream problem;
        if (total != globalRows) {
            problem << "the processes own " << total << " rows of a system of " << globalRows;
        } else if (globalRows > std::numeric_limits<PetscInt>::max()) {
            problem << "a system of " << globalRows << " rows is more than PETSc's indices reach";
        } else if (A.rows() < owned || b.size() < owned || x.size() < owned ||
                   static_cast<std::size_t>(A.cols()) > localUnknowns) {
            problem << "rank " << communicator.rank() << ": a matrix of " << A.rows() << " x " << A.cols()
                    << ", b of " << b.size() << " and x of " << x.size() << " for " << ownedRows << " owned rows and "
                    << localUnknowns << " local unknowns";
        } else if (globalIndex) {
            std::vector<bool> seen(ownedRows, false);
            for (std::size_t i = 0; i < ownedRows; ++i) {
                const std::int64_t g = globalIndex[i];
                if (g < first || g >= last || seen[static_cast<std::size_t>(g - first)]) {
                    problem << "rank " << communicator.rank() << ": owned unknown " << i << " has the global row "
                            << g << ", not one of its own rows [" << first << ", " << last << ") once";
                    break;
                }
                seen[static_cast<std::size_t>(g - first)] = true;
            }
            const std::int64_t* beyond = std::find_if(globalIndex + ownedRows, globalIndex + localUnknowns,
                                                      [&](std::int64_t g) { return g >= globalRows; });
            if (beyond != globalIndex + localUnknowns) {
                problem << "rank " << communicator.rank() << ": local unknown " << beyond - globalIndex
                        << " has the global row " << *beyond << " of a system of " << globalRows;
            }
        }
        checkTogether(communicator, problem.str());
    }
    const auto globalOf = [&](Eigen::Index local) -> std::int64_t {
        return globalIndex ? globalIndex[local] : static_cast<std::int64_t>(local);
    };
    if (globalRows == 0) {
        return {0, 0, true};
    }
    petscErrorMessage().clear();
    const MPI_Comm comm = mpiComm(communicator);
    const auto localRows = static_cast<PetscInt>(ownedRows);
    const auto globalSize = static_cast<PetscInt>(globalRows);

    // M = -A: this process's rows with global columns, preallocated exactly, so that
    // assembly neither allocates nor communicates (no row belongs to another process).
    std::vector<PetscInt> diagonalCount(ownedRows, 0);
    std::vector<PetscInt> offDiagonalCount(ownedRows, 0);
    const int* outer = A.outerIndexPtr();
    const int* inner = A.innerIndexPtr();
    const scalar* values = A.valuePtr();
    const auto isCompressed = A.isCompressed();
    const int* nonZeros = A.innerNonZeroPtr();
    const auto rowEnd = [&](Eigen::Index i) { return isCompressed ? outer[i + 1] : outer[i] + nonZeros[i]; };
    for (Eigen::Index i = 0; i < owned; ++i) {
        const auto local = static_cast<std::size_t>(globalOf(i) - first);
        for (int k = outer[i]; k < rowEnd(i); ++k) {
            const std::int64_t g = globalOf(inner[k]);
            if (g >= first && g < last) {
                ++diagonalCount[local];
            } else if (g >= 0) {
                ++offDiagonalCount[local];
            }
        }
        // At most a whole row: a column repeated (two local copies of one unknown, whose
        // entries MatSetValues adds) is counted twice.
        diagonalCount[local] = std::min(diagonalCount[local], localRows);
        offDiagonalCount[local] = std::min(offDiagonalCount[local], globalSize - localRows);
    }
    OwnedMat M;
    check(MatCreate(comm, M.out()), "MatCreate");
    check(MatSetSizes(M, localRows, localRows, globalSize, globalSize), "MatSetSizes");
    check(MatSetType(M, MATAIJ), "MatSetType");
    check(MatSeqAIJSetPreallocation(M, 0, diagonalCount.data()), "MatSeqAIJSetPreallocation");
    check(MatMPIAIJSetPreallocation(M, 0, diagonalCount.data(), 0, offDiagonalCount.data()),
          "MatMPIAIJSetPreallocation");
    check(MatSetOption(M, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE), "MatSetOption");
    std::vector<PetscInt> columns;
    std::vector<PetscScalar> row;
    for (Eigen::Index i = 0; i < owned; ++i) {
        columns.clear();
        row.clear();
        for (int k = outer[i]; k < rowEnd(i); ++k) {
            const std::int64_t g = globalOf(inner[k]);
            if (g >= 0) {
                columns.push_back(static_cast<PetscInt>(g));
                row.push_back(-values[k]);
            }
        }
        const auto global = static_cast<PetscInt>(globalOf(i));
        check(MatSetValues(M, 1, &global, static_cast<PetscInt>(columns.size()), columns.data(), row.data(),
                           ADD_VALUES),
              "MatSetValues");
    }
    check(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
    check(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
    if (symmetric_) {
        // GAMG and hypre take these as hints (GAMG's eigenvalue estimates use CG on an SPD matrix).
        check(MatSetOption(M, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
        check(MatSetOption(M, MAT_SPD, PETSC_TRUE), "MatSetOption");
    }

    // c = -b and the initial guess, by global row.
    OwnedVec X, C, R;
    check(MatCreateVecs(M, X.out(), C.out()), "MatCreateVecs");
    check(VecDuplicate(C, R.out()), "VecDuplicate");
    {
        PetscScalar* c = nullptr;
        PetscScalar* guess = nullptr;
        check(VecGetArray(C, &c), "VecGetArray");
        check(VecGetArray(X, &guess), "VecGetArray");
        for (Eigen::Index i = 0; i < owned; ++i) {
            const auto local = static_cast<std::size_t>(globalOf(i) - first);
            c[local] = -b[i];
            guess[local] = x[i];
        }
        check(VecRestoreArray(X, &guess), "VecRestoreArray");
        check(VecRestoreArray(C, &c), "VecRestoreArray");
    }
    PetscReal bNorm = 0;
    check(VecNorm(C, NORM_2, &bNorm), "VecNorm");
    if (bNorm == 0) {
        // As the other solvers: x = 0 (PETSc would iterate relative to |A x0| instead).
        for (Eigen::Index i = 0; i < owned; ++i) {
            x[i] = 0;
        }
        return {0, 0, true};
    }

    // The KSP and its PC read their options from the solve's own database: it must outlive them.
    OwnedOptions options;
    check(PetscOptionsCreate(options.out()), "PetscOptionsCreate");
    OwnedKsp ksp;
    check(KSPCreate(comm, ksp.out()), "KSPCreate");
    check(PetscObjectSetOptions(reinterpret_cast<PetscObject>(static_cast<KSP>(ksp)), options),
          "PetscObjectSetOptions");
    check(KSPSetType(ksp, symmetric_ ? KSPCG : KSPBCGS), "KSPSetType");
    check(KSPSetOperators(ksp, M, M), "KSPSetOperators");
    // |c - M x| <= tolerance |c|: with a nonzero initial guess and the unpreconditioned norm
    // PETSc's default test is relative to |b| (KSPConvergedDefault), as our other solvers'.
    // BiCGSTAB gives the unpreconditioned norm with the preconditioner on the right, which
    // KSP then chooses.
    check(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    check(KSPSetTolerances(ksp, settings_.tolerance, PETSC_DEFAULT, PETSC_DEFAULT, settings_.maxIter),
          "KSPSetTolerances");
    check(KSPSetInitialGuessNonzero(ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    PC pc = nullptr;
    check(KSPGetPC(ksp, &pc), "KSPGetPC");
    TwoLevelShell twoLevelShell;  // outlives the solve
    switch (preconditioner_) {
    case Preconditioner::boomerAMG:
        // hypre's error flag is global and sticky, and PETSc takes it for the result of each
        // hypre call: one failed set-up (here or in our own BoomerAMG) would fail every later one.
        HYPRE_ClearAllErrors();
        check(PCSetType(pc, PCHYPRE), "PCSetType");
        check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType");
        setBoomerAMGOptions(options, settings_.boomerAMG);
        break;
    case Preconditioner::gamg:
        check(PCSetType(pc, PCGAMG), "PCSetType");
        break;
    case Preconditioner::jacobi:
        check(PCSetType(pc, PCJACOBI), "PCSetType");
        break;
    case Preconditioner::none:
        check(PCSetType(pc, PCNONE), "PCSetType");
        break;
    case Preconditioner::twoLevel:
        twoLevelShell.preconditioner = &twoLevel_;
        twoLevelShell.petscIndex.resize(ownedRows);
        for (std::size_t i = 0; i < ownedRows; ++i) {
            twoLevelShell.petscIndex[i] = static_cast<PetscInt>(globalOf(static_cast<Eigen::Index>(i)) - first);
        }
        twoLevelShell.r.resize(ownedRows);
        twoLevelShell.z.resize(ownedRows);
        if (globalIndex) {
            twoLevel_.setUp(communicator, A, ownedRows, globalIndex, localUnknowns);
        } else {
            std::vector<std::int64_t> identity(localUnknowns);
            std::iota(identity.begin(), identity.end(), std::int64_t{0});
            twoLevel_.setUp(communicator, A, ownedRows, identity.data(), localUnknowns);
        }
        check(PCSetType(pc, PCSHELL), "PCSetType");
        check(PCShellSetContext(pc, &twoLevelShell), "PCShellSetContext");
        check(PCShellSetApply(pc, applyTwoLevel), "PCShellSetApply");
        break;
    }
    check(KSPSetFromOptions(ksp), "KSPSetFromOptions");
    check(KSPSolve(ksp, C, X), "KSPSolve");
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    PetscInt iterations = 0;
    check(KSPGetConvergedReason(ksp, &reason), "KSPGetConvergedReason");
    check(KSPGetIterationNumber(ksp, &iterations), "KSPGetIterationNumber");

    // The true residual, over the whole system (the norms reduce over all processes).
    PetscReal rNorm = 0;
    PetscReal xNorm = 0;
    check(MatMult(M, X, R), "MatMult");
    check(VecAYPX(R, -1.0, C), "VecAYPX");
    check(VecNorm(R, NORM_2, &rNorm), "VecNorm");
    check(VecNorm(X, NORM_2, &xNorm), "VecNorm");
    {
        const PetscScalar* solution = nullptr;
        check(VecGetArrayRead(X, &solution), "VecGetArrayRead");
        for (Eigen::Index i = 0; i < owned; ++i) {
            x[i] = solution[globalOf(i) - first];
        }
        check(VecRestoreArrayRead(X, &solution), "VecRestoreArrayRead");
    }
    const scalar residual = rNorm / bNorm;
    return {static_cast<int>(iterations), residual, reason > 0 && std::isfinite(xNorm)};
}

} // namespace mps::numerics
