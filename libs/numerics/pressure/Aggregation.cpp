#include "numerics/pressure/Aggregation.hpp"

#include "numerics/Parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <vector>

namespace mps::numerics {

void aggregate(const SparseMatrix& A, int rows, int depth, Aggregates& aggregates)
{
    const int n = rows;
    std::vector<int>& aggregateOf = aggregates.of;
    aggregateOf.assign(static_cast<std::size_t>(n), -1);
    const int maxThreads = n > parallelThreshold ? omp_get_max_threads() : 1;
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
            if (aggregateOf[seed] >= 0) {
                continue;
            }
            const int a = static_cast<int>(starts.size()) - 1;  // numbered within the thread
            aggregateOf[seed] = a;
            // Breadth first: the members of one hop follow those of the hop before.
            std::size_t hopBegin = members.size();
            members.push_back(seed);
            for (int hop = 0; hop < depth; ++hop) {
                const std::size_t hopEnd = members.size();
                for (std::size_t m = hopBegin; m < hopEnd; ++m) {
                    const int i = members[m];
                    for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                        const int j = A.innerIndexPtr()[k];
                        if (j >= begin && j < end && aggregateOf[j] < 0) {
                            aggregateOf[j] = a;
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
            int total = 0;
            for (int t = 0; t < threads; ++t) {
                total += static_cast<int>(threadAggregates[static_cast<std::size_t>(t)].starts.size()) - 1;
            }
            aggregates.members.resize(static_cast<std::size_t>(n));
            aggregates.start.resize(static_cast<std::size_t>(total) + 1);
            aggregates.start[static_cast<std::size_t>(total)] = n;
        }
        for (int i = begin; i < end; ++i) {
            aggregateOf[i] += firstAggregate;
        }
        std::copy(members.begin(), members.end(), aggregates.members.begin() + firstMember);
        for (std::size_t a = 0; a + 1 < starts.size(); ++a) {
            aggregates.start[static_cast<std::size_t>(firstAggregate) + a] = firstMember + starts[a];
        }
    }
}

} // namespace mps::numerics
