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
    aggregate(A);
    coarse_ = factoriseCoarse(A);
    return true;
}

void TwoLevelPreconditioner::aggregate(const SparseMatrix& A)
{
    const auto n = static_cast<int>(A.rows());
    aggregateOf_.assign(static_cast<std::size_t>(n), -1);
    members_.clear();
    memberStart_.assign(1, 0);
    for (int seed = 0; seed < n; ++seed) {
        if (aggregateOf_[seed] >= 0) {
            continue;
        }
        const int a = static_cast<int>(memberStart_.size()) - 1;
        aggregateOf_[seed] = a;
        // Breadth first: the members of one hop follow those of the hop before.
        std::size_t hopBegin = members_.size();
        members_.push_back(seed);
        for (int hop = 0; hop < depth_; ++hop) {
            const std::size_t hopEnd = members_.size();
            for (std::size_t m = hopBegin; m < hopEnd; ++m) {
                const int i = members_[m];
                for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                    const int j = A.innerIndexPtr()[k];
                    if (aggregateOf_[j] < 0) {
                        aggregateOf_[j] = a;
                        members_.push_back(j);
                    }
                }
            }
            hopBegin = hopEnd;
        }
        memberStart_.push_back(static_cast<int>(members_.size()));
    }
}

bool TwoLevelPreconditioner::factoriseCoarse(const SparseMatrix& A)
{
    // E = Z^T M Z, column by column: every entry of M = -A in the rows of aggregate a summed
    // into the aggregate of its column (E is symmetric, so column a is row a). Each thread
    // builds the columns of a contiguous range of aggregates, then copies them into place.
    const int count = static_cast<int>(memberStart_.size()) - 1;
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
            for (int m = memberStart_[a]; m < memberStart_[a + 1]; ++m) {
                const int i = members_[m];
                for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                    const int b = aggregateOf_[A.innerIndexPtr()[k]];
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
    const auto n = static_cast<std::ptrdiff_t>(r.size());
    z.resize(n);
    if (!coarse_) {
        z = inverseDiagonal_.cwiseProduct(r);
        return;
    }
    const auto count = static_cast<std::ptrdiff_t>(memberStart_.size()) - 1;
#pragma omp parallel for schedule(static) if (n > parallelThreshold)
    for (std::ptrdiff_t a = 0; a < count; ++a) {
        scalar sum = 0;
        for (int m = memberStart_[a]; m < memberStart_[a + 1]; ++m) {
            sum += r[members_[m]];
        }
        coarseResidual_[a] = sum;
    }
    coarseSolution_ = coarseSolver_.solve(coarseResidual_);
    const DenseVector& coarse = coarseSolution_;
#pragma omp parallel for schedule(static) if (n > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        z[i] = inverseDiagonal_[i] * r[i] + coarse[aggregateOf_[i]];
    }
}

} // namespace mps::numerics
