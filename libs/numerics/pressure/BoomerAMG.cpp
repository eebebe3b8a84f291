#include "numerics/pressure/BoomerAMG.hpp"

#include "parallel/Communicator.hpp"

#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include <algorithm>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

namespace mps::numerics {

namespace {

// The sanitizer build's leak check ignores what OpenMPI allocates in MPI_Init and does not
// free (its plug-ins are unloaded at MPI_Finalize, so their stacks cannot even be named).
struct IgnoreLeaksOfMpi {
#if defined(__SANITIZE_ADDRESS__)
    IgnoreLeaksOfMpi() { __lsan_disable(); }
    ~IgnoreLeaksOfMpi() { __lsan_enable(); }
#endif
};

// hypre for this process, from the first BoomerAMG to exit. MPI comes from
// parallel::ensureMpi(), whose session was constructed first and so is destroyed after this
// one: hypre is finalised before MPI. PETSc's PCHYPRE (pressure/PetscSolver.hpp) uses the
// same hypre library, and Debian's PETSc 3.18 calls neither HYPRE_Init nor HYPRE_Finalize
// with this hypre (2.26, older than PETSc's 2.28 for that); hypre creates its state at first
// use and HYPRE_Init only when it is missing, so both work in either order in one process
// (tests/numerics/PetscSolver.cpp).
class HypreSession {
public:
    HypreSession()
    {
        [[maybe_unused]] const IgnoreLeaksOfMpi ignore;
        parallel::ensureMpi();
        HYPRE_Init();
    }
    ~HypreSession()
    {
        [[maybe_unused]] const IgnoreLeaksOfMpi ignore;
        HYPRE_Finalize();
    }
    HypreSession(const HypreSession&) = delete;
    HypreSession& operator=(const HypreSession&) = delete;
};

void startHypre()
{
    static const HypreSession session;
}

} // namespace

// One process's matrix, right-hand side and correction in hypre's ParCSR form, and the
// hierarchy built from the matrix.
struct BoomerAMGPreconditioner::Hierarchy {
    HYPRE_IJMatrix matrix = nullptr;
    HYPRE_IJVector residual = nullptr;
    HYPRE_IJVector correction = nullptr;
    HYPRE_Solver amg = nullptr;
    std::vector<HYPRE_BigInt> rows;

    // Of M = -A.
    explicit Hierarchy(const SparseMatrix& A, const BoomerAMGSettings& s)
    {
        const auto n = static_cast<HYPRE_BigInt>(A.rows());
        rows.resize(static_cast<std::size_t>(n));
        std::iota(rows.begin(), rows.end(), HYPRE_BigInt(0));
        std::vector<HYPRE_Int> sizes(rows.size());
        for (std::size_t i = 0; i < rows.size(); ++i) {
            sizes[i] = A.outerIndexPtr()[i + 1] - A.outerIndexPtr()[i];
        }
        std::vector<HYPRE_BigInt> columns(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
        std::vector<scalar> values(static_cast<std::size_t>(A.nonZeros()));
        std::transform(A.valuePtr(), A.valuePtr() + A.nonZeros(), values.begin(), std::negate<>());

        HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &matrix);
        HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR);
        HYPRE_IJMatrixSetRowSizes(matrix, sizes.data());
        HYPRE_IJMatrixInitialize(matrix);
        HYPRE_IJMatrixSetValues(matrix, static_cast<HYPRE_Int>(n), sizes.data(), rows.data(), columns.data(),
                                values.data());
        HYPRE_IJMatrixAssemble(matrix);
        for (HYPRE_IJVector* v : {&residual, &correction}) {
            HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, v);
            HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
            HYPRE_IJVectorInitialize(*v);
            HYPRE_IJVectorAssemble(*v);
        }

        HYPRE_BoomerAMGCreate(&amg);
        HYPRE_BoomerAMGSetPrintLevel(amg, 0);
        HYPRE_BoomerAMGSetMaxIter(amg, 1);  // a preconditioner: one cycle, no convergence test
        HYPRE_BoomerAMGSetTol(amg, 0.0);
        HYPRE_BoomerAMGSetCoarsenType(amg, s.coarsening);
        HYPRE_BoomerAMGSetStrongThreshold(amg, s.strongThreshold);
        HYPRE_BoomerAMGSetAggNumLevels(amg, s.aggressiveLevels);
        HYPRE_BoomerAMGSetInterpType(amg, 6);  // extended+i, the interpolation PMIS and HMIS need
        HYPRE_BoomerAMGSetPMaxElmts(amg, s.interpolationElements);
        HYPRE_BoomerAMGSetRelaxType(amg, s.smoother);
        HYPRE_BoomerAMGSetNumSweeps(amg, s.smootherSweeps);
    }

    ~Hierarchy()
    {
        if (amg) {
            HYPRE_BoomerAMGDestroy(amg);
        }
        for (HYPRE_IJVector v : {residual, correction}) {
            if (v) {
                HYPRE_IJVectorDestroy(v);
            }
        }
        if (matrix) {
            HYPRE_IJMatrixDestroy(matrix);
        }
    }
    Hierarchy(const Hierarchy&) = delete;
    Hierarchy& operator=(const Hierarchy&) = delete;

    HYPRE_ParCSRMatrix parMatrix() const
    {
        void* object = nullptr;
        HYPRE_IJMatrixGetObject(matrix, &object);
        return static_cast<HYPRE_ParCSRMatrix>(object);
    }
    static HYPRE_ParVector parVector(HYPRE_IJVector v)
    {
        void* object = nullptr;
        HYPRE_IJVectorGetObject(v, &object);
        return static_cast<HYPRE_ParVector>(object);
    }
};

BoomerAMGPreconditioner::BoomerAMGPreconditioner(const PressureSolverSettings& settings)
    : settings_(settings.boomerAMG)
{
    startHypre();
}

BoomerAMGPreconditioner::~BoomerAMGPreconditioner() = default;

bool BoomerAMGPreconditioner::setUp(const SparseMatrix& A)
{
    hierarchy_.reset();
    if (A.rows() == 0) {
        return true;
    }
    hierarchy_ = std::make_unique<Hierarchy>(A, settings_);
    const Hierarchy& h = *hierarchy_;
    HYPRE_ClearAllErrors();
    HYPRE_BoomerAMGSetup(h.amg, h.parMatrix(), Hierarchy::parVector(h.residual), Hierarchy::parVector(h.correction));
    return HYPRE_GetError() == 0;
}

void BoomerAMGPreconditioner::apply(const DenseVector& r, DenseVector& z) const
{
    z.setZero(r.size());
    if (!hierarchy_) {
        return;
    }
    const Hierarchy& h = *hierarchy_;
    const auto n = static_cast<HYPRE_Int>(h.rows.size());
    HYPRE_IJVectorSetValues(h.residual, n, h.rows.data(), r.data());
    HYPRE_IJVectorSetValues(h.correction, n, h.rows.data(), z.data());
    HYPRE_BoomerAMGSolve(h.amg, h.parMatrix(), Hierarchy::parVector(h.residual), Hierarchy::parVector(h.correction));
    HYPRE_IJVectorGetValues(h.correction, n, h.rows.data(), z.data());
}

} // namespace mps::numerics
