#include "numerics/pressure/DistributedTwoLevel.hpp"

#include "parallel/ParticleRows.hpp"

#include <algorithm>
#include <numeric>

namespace mps::numerics {

namespace {

struct CoarseEntry {
    int row;
    int column;
    scalar value;
};

} // namespace

bool DistributedTwoLevel::setUp(const parallel::Communicator& comm, const SparseMatrix& A, std::size_t ownedRows,
                                const std::int64_t* globalIndex, std::size_t localUnknowns)
{
    comm_ = &comm;
    const auto own = static_cast<int>(ownedRows);
    inverseDiagonal_.assign(ownedRows, 0);
    for (int i = 0; i < own; ++i) {
        const scalar diagonal = -A.coeff(i, i);
        if (!(diagonal > 0)) {
            return false;
        }
        inverseDiagonal_[static_cast<std::size_t>(i)] = 1 / diagonal;
    }
    aggregate(A, own, depth_, aggregates_);
    const std::vector<std::int64_t> aggregateCounts = comm.allGather(aggregates_.count());
    aggregateCounts_.assign(aggregateCounts.begin(), aggregateCounts.end());
    firstAggregate_ = std::accumulate(aggregateCounts_.begin(), aggregateCounts_.begin() + comm.rank(), 0);
    coarseSize_ = std::accumulate(aggregateCounts_.begin(), aggregateCounts_.end(), 0);
    residual_.resize(static_cast<std::size_t>(aggregates_.count()));
    coarseResidual_.resize(coarseSize_);

    // The global aggregate of every local unknown: the own ones', and the halo's asked of
    // their owners (by global row; each process owns a contiguous block of rows).
    const std::vector<std::int64_t> rows = comm.allGather(static_cast<std::int64_t>(ownedRows));
    std::vector<std::int64_t> rowStart(rows.size() + 1, 0);
    std::partial_sum(rows.begin(), rows.end(), rowStart.begin() + 1);
    const std::int64_t first = rowStart[static_cast<std::size_t>(comm.rank())];
    std::vector<int> localOfRow(ownedRows);
    for (int i = 0; i < own; ++i) {
        localOfRow[static_cast<std::size_t>(globalIndex[i] - first)] = i;
    }
    std::vector<int> aggregateOf(localUnknowns, -1);
    for (int i = 0; i < own; ++i) {
        aggregateOf[static_cast<std::size_t>(i)] = firstAggregate_ + aggregates_.of[static_cast<std::size_t>(i)];
    }
    const auto ranks = static_cast<std::size_t>(comm.size());
    std::vector<std::vector<std::int64_t>> asked(ranks);
    std::vector<std::vector<std::size_t>> askedFor(ranks);  // the local unknowns asked about
    for (std::size_t c = ownedRows; c < localUnknowns; ++c) {
        const std::int64_t g = globalIndex[c];
        if (g < 0) {
            continue;
        }
        const auto owner = static_cast<std::size_t>(std::upper_bound(rowStart.begin(), rowStart.end(), g) -
                                                    rowStart.begin() - 1);
        asked[owner].push_back(g);
        askedFor[owner].push_back(c);
    }
    std::vector<parallel::Buffer> questions(ranks);
    for (std::size_t r = 0; r < ranks; ++r) {
        questions[r] = parallel::bytesOf(std::span<const std::int64_t>(asked[r]));
    }
    std::vector<parallel::Buffer> answers(ranks);
    const std::vector<parallel::Buffer> received = comm.exchange(std::move(questions));
    for (std::size_t r = 0; r < ranks; ++r) {
        const std::vector<std::int64_t> wanted = parallel::joined<std::int64_t>({received[r]});
        std::vector<int> reply;
        reply.reserve(wanted.size());
        for (const std::int64_t g : wanted) {
            reply.push_back(aggregateOf[static_cast<std::size_t>(localOfRow[static_cast<std::size_t>(g - first)])]);
        }
        answers[r] = parallel::bytesOf(std::span<const int>(reply));
    }
    const std::vector<parallel::Buffer> replies = comm.exchange(std::move(answers));
    for (std::size_t r = 0; r < ranks; ++r) {
        std::vector<int> theirs(askedFor[r].size());
        parallel::BufferReader(replies[r]).read(std::span<int>(theirs));
        for (std::size_t k = 0; k < theirs.size(); ++k) {
            aggregateOf[askedFor[r][k]] = theirs[k];
        }
    }

    // The rows of E of the own aggregates, each summed, then all of E on every process.
    std::vector<CoarseEntry> entries;
    std::vector<int> at(static_cast<std::size_t>(coarseSize_), -1);
    std::vector<std::pair<int, scalar>> row;
    for (int a = 0; a < aggregates_.count(); ++a) {
        row.clear();
        for (int m = aggregates_.start[static_cast<std::size_t>(a)]; m < aggregates_.start[static_cast<std::size_t>(a) + 1]; ++m) {
            const int i = aggregates_.members[static_cast<std::size_t>(m)];
            for (int k = A.outerIndexPtr()[i]; k < A.outerIndexPtr()[i + 1]; ++k) {
                const int b = aggregateOf[static_cast<std::size_t>(A.innerIndexPtr()[k])];
                if (b < 0) {
                    continue;  // a dropped column (p = 0 where it is owned)
                }
                if (at[static_cast<std::size_t>(b)] < 0) {
                    at[static_cast<std::size_t>(b)] = static_cast<int>(row.size());
                    row.emplace_back(b, 0);
                }
                row[static_cast<std::size_t>(at[static_cast<std::size_t>(b)])].second -= A.valuePtr()[k];
            }
        }
        for (const auto& [b, value] : row) {
            at[static_cast<std::size_t>(b)] = -1;
            entries.push_back({firstAggregate_ + a, b, value});
        }
    }
    const std::vector<CoarseEntry> all =
        parallel::joined<CoarseEntry>(comm.allGather(parallel::bytesOf(std::span<const CoarseEntry>(entries))));
    std::vector<Eigen::Triplet<scalar, int>> triplets;
    triplets.reserve(all.size());
    for (const CoarseEntry& e : all) {
        triplets.emplace_back(e.row, e.column, e.value);
    }
    CoarseMatrix E(coarseSize_, coarseSize_);
    E.setFromTriplets(triplets.begin(), triplets.end());
    coarseSolver_.compute(E);
    // Every process factorised the same E, so all agree.
    coarse_ = coarseSolver_.info() == Eigen::Success;
    return true;
}

void DistributedTwoLevel::apply(const scalar* r, scalar* z) const
{
    const auto own = inverseDiagonal_.size();
    for (std::size_t i = 0; i < own; ++i) {
        z[i] = inverseDiagonal_[i] * r[i];
    }
    if (!coarse_) {
        return;
    }
    for (int a = 0; a < aggregates_.count(); ++a) {
        scalar sum = 0;
        for (int m = aggregates_.start[static_cast<std::size_t>(a)]; m < aggregates_.start[static_cast<std::size_t>(a) + 1]; ++m) {
            sum += r[aggregates_.members[static_cast<std::size_t>(m)]];
        }
        residual_[static_cast<std::size_t>(a)] = sum;
    }
    comm_->allGather(residual_, aggregateCounts_, std::span<scalar>(coarseResidual_.data(), coarseResidual_.size()));
    coarseSolution_ = coarseSolver_.solve(coarseResidual_);
    for (std::size_t i = 0; i < own; ++i) {
        z[i] += coarseSolution_[firstAggregate_ + aggregates_.of[i]];
    }
}

} // namespace mps::numerics
