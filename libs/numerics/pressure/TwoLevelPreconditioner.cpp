#include "numerics/pressure/TwoLevelPreconditioner.hpp"

#include "numerics/Parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace mps::numerics {

TwoLevelPreconditioner::TwoLevelPreconditioner(const PressureSolverSettings& settings)
    : depth_(settings.aggregateDepth)
{
}

bool TwoLevelPreconditioner::setUp(const SparseMatrix& A)
{
    if (!invertDiagonal(A, inverseDiagonal_)) {
        return false;
    }
    aggregate(A, static_cast<int>(A.rows()), depth_, aggregates_);
    coarse_ = factoriseCoarse(A);
    return true;
}

bool TwoLevelPreconditioner::factoriseCoarse(const SparseMatrix& A)
{
    // E = Z^T M Z, column by column: every entry of M = -A in the rows of aggregate a summed
    // into the aggregate of its column (E is symmetric, so column a is row a). Each thread
    // builds the columns of a contiguous range of aggregates, then copies them into place.
    const int count = static_cast<int>(aggregates_.start.size()) - 1;
    CoarseMatrix E(count, count);
    int* outer = E.outerIndexPtr();
    outer[0] = 0;
#pragma omp parallel if (A.rows() > parallelThreshold)
    {
        const int threads = omp_get_num_threads();
        const int thread = omp_get_thread_num();
        const int begin = static_cast<int>(static_cast<long>(count) * thread / threads);
        const int end = static_cast<int>(static_cast<long>(count) * (thread + 1) / threads);
        std::vector<int> at(static_cast<std::size_t>(count), -1);  // position of aggregate b in the column
        std::vector<std::pair<int, scalar>> column;
        std::vector<std::pair<int, scalar>> columns;  // this thread's columns, one after another
        for (int a = begin; a < end; ++a) {
            column.clear();
            for (int m = aggregates_.start[a]; m < aggregates_.start[a + 1]; ++m) {
                const int i = aggregates_.members[m];
                for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                    const int b = aggregates_.of[A.innerIndexPtr()[k]];
                    if (at[b] < 0) {
                        at[b] = static_cast<int>(column.size());
                        column.emplace_back(b, 0);
                    }
                    column[at[b]].second -= A.valuePtr()[k];
                }
            }
            std::sort(column.begin(), column.end());
            for (const auto& entry : column) {
                at[entry.first] = -1;
            }
            columns.insert(columns.end(), column.begin(), column.end());
            outer[a + 1] = static_cast<int>(column.size());
        }
#pragma omp barrier
#pragma omp single
        {
            for (int a = 0; a < count; ++a) {
                outer[a + 1] += outer[a];
            }
            E.resizeNonZeros(outer[count]);
        }
        int place = outer[begin];
        for (const auto& [b, value] : columns) {
            E.innerIndexPtr()[place] = b;
            E.valuePtr()[place] = value;
            ++place;
        }
    }
    coarseSolver_.compute(E);
    coarseResidual_.resize(count);
    return coarseSolver_.info() == Eigen::Success;
}

void TwoLevelPreconditioner::apply(const DenseVector& r, DenseVector& z) const
{
    applyAndDot(r, z);
}

scalar TwoLevelPreconditioner::applyAndDot(const DenseVector& r, DenseVector& z) const
{
    const auto n = static_cast<std::ptrdiff_t>(r.size());
    const bool parallel = n > parallelThreshold;
    z.resize(n);
    scalar rz = 0;
    if (!coarse_) {
#pragma omp parallel for schedule(static) reduction(+ : rz) if (parallel)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            z[i] = inverseDiagonal_[i] * r[i];
            rz += r[i] * z[i];
        }
        return rz;
    }
    const auto count = static_cast<std::ptrdiff_t>(aggregates_.start.size()) - 1;
#pragma omp parallel for schedule(static) if (parallel)
    for (std::ptrdiff_t a = 0; a < count; ++a) {
        scalar sum = 0;
        for (int m = aggregates_.start[a]; m < aggregates_.start[a + 1]; ++m) {
            sum += r[aggregates_.members[m]];
        }
        coarseResidual_[a] = sum;
    }
    coarseSolution_ = coarseSolver_.solve(coarseResidual_);
    const DenseVector& coarse = coarseSolution_;
#pragma omp parallel for schedule(static) reduction(+ : rz) if (parallel)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        z[i] = inverseDiagonal_[i] * r[i] + coarse[aggregates_.of[i]];
        rz += r[i] * z[i];
    }
    return rz;
}

} // namespace mps::numerics
