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
    // Each thread aggregates the unknowns of its own contiguous range, growing no aggregate
    // across the range's ends, so that the aggregation is not a serial part of every step.
    // With one thread it is the plain greedy aggregation of all unknowns.
    const auto n = static_cast<int>(A.rows());
    aggregateOf_.assign(static_cast<std::size_t>(n), -1);
    const int maxThreads = A.rows() > parallelThreshold ? omp_get_max_threads() : 1;
    // Each thread's lists on cache lines of their own (see PartnerBuffer).
    struct alignas(64) ThreadAggregates {
        std::vector<int> members;
        std::vector<int> starts;
    };
    std::vector<ThreadAggregates> threadAggregates(static_cast<std::size_t>(maxThreads));
#pragma omp parallel num_threads(maxThreads)
    {
        const int threads = omp_get_num_threads();
        const int thread = omp_get_thread_num();
        const int begin = static_cast<int>(static_cast<long>(n) * thread / threads);
        const int end = static_cast<int>(static_cast<long>(n) * (thread + 1) / threads);
        std::vector<int>& members = threadAggregates[static_cast<std::size_t>(thread)].members;
        std::vector<int>& starts = threadAggregates[static_cast<std::size_t>(thread)].starts;
        starts.assign(1, 0);
        for (int seed = begin; seed < end; ++seed) {
            if (aggregateOf_[seed] >= 0) {
                continue;
            }
            const int a = static_cast<int>(starts.size()) - 1;  // numbered within the thread
            aggregateOf_[seed] = a;
            // Breadth first: the members of one hop follow those of the hop before.
            std::size_t hopBegin = members.size();
            members.push_back(seed);
            for (int hop = 0; hop < depth_; ++hop) {
                const std::size_t hopEnd = members.size();
                for (std::size_t m = hopBegin; m < hopEnd; ++m) {
                    const int i = members[m];
                    for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                        const int j = A.innerIndexPtr()[k];
                        if (j >= begin && j < end && aggregateOf_[j] < 0) {
                            aggregateOf_[j] = a;
                            members.push_back(j);
                        }
                    }
                }
                hopBegin = hopEnd;
            }
            starts.push_back(static_cast<int>(members.size()));
        }
#pragma omp barrier
        // Thread t's aggregates and members follow those of the threads before it.
        int firstAggregate = 0;
        int firstMember = 0;
        for (int t = 0; t < thread; ++t) {
            firstAggregate += static_cast<int>(threadAggregates[static_cast<std::size_t>(t)].starts.size()) - 1;
            firstMember += static_cast<int>(threadAggregates[static_cast<std::size_t>(t)].members.size());
        }
#pragma omp single
        {
            int aggregates = 0;
            for (int t = 0; t < threads; ++t) {
                aggregates += static_cast<int>(threadAggregates[static_cast<std::size_t>(t)].starts.size()) - 1;
            }
            members_.resize(static_cast<std::size_t>(n));
            memberStart_.resize(static_cast<std::size_t>(aggregates) + 1);
            memberStart_[static_cast<std::size_t>(aggregates)] = n;
        }
        for (int i = begin; i < end; ++i) {
            aggregateOf_[i] += firstAggregate;
        }
        std::copy(members.begin(), members.end(), members_.begin() + firstMember);
        for (std::size_t a = 0; a + 1 < starts.size(); ++a) {
            memberStart_[static_cast<std::size_t>(firstAggregate) + a] = firstMember + starts[a];
        }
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
    const auto count = static_cast<std::ptrdiff_t>(memberStart_.size()) - 1;
#pragma omp parallel for schedule(static) if (parallel)
    for (std::ptrdiff_t a = 0; a < count; ++a) {
        scalar sum = 0;
        for (int m = memberStart_[a]; m < memberStart_[a + 1]; ++m) {
            sum += r[members_[m]];
        }
        coarseResidual_[a] = sum;
    }
    coarseSolution_ = coarseSolver_.solve(coarseResidual_);
    const DenseVector& coarse = coarseSolution_;
#pragma omp parallel for schedule(static) reduction(+ : rz) if (parallel)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
        z[i] = inverseDiagonal_[i] * r[i] + coarse[aggregateOf_[i]];
        rz += r[i] * z[i];
    }
    return rz;
}

} // namespace mps::numerics
