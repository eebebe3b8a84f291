#pragma once
// Description
//     Race-free, deterministic assembly of the compressed rows a neighbour search produces,
//     shared by the strategies. Searches run in the cell order of a CellGrid (sorted
//     indices); the neighbour list's rows are written in the caller's particle order
//     through order[] (sorted index -> particle index).
//
//       PartnerBuffer,        candidates tested without a branch: every tested particle is
//       appendCloser          written, only the closer ones advance the buffer
//       buildOwnRows          forEach(s, emit) calls emit(b, r2) for every partner of s;
//                             a count pass, a prefix sum and a fill pass, in parallel over
//                             particles with nothing shared (allPairs, cellLinked)
//       refineOwnRows         the neighbour list from a full Verlet list, each particle from
//                             its own row: one pass per thread into its buffer, then the rows
//                             are placed (both Verlet strategies)
//       SymmetricRowBuilder   each pair is found once, from its lower sorted index, kept in
//                             the thread's pair buffer and written to both rows. Threads own
//                             contiguous ranges of sorted particles; the lower half of a row
//                             (partners below it) is counted per thread in a window of the
//                             sorted indices the thread's stencils reach, so the fill pass
//                             writes to disjoint places. Rows are: partners below in
//                             ascending sorted order, then partners above in search order,
//                             whatever the thread count. It builds the neighbour list
//                             (smallCellDirect) or a full Verlet list (smallCellVerlet).
//       CandidateRowBuilder   a full Verlet list, each particle's row appended by its thread
//                             to the thread's buffer in one pass, then concatenated (cellVerlet)
//     The thread loops of refineOwnRows and CandidateRowBuilder look alike but are kept
//     apart: merged into one helper, cellVerlet's Verlet build measured 20-30% slower in
//     every run (the generated code, not the work, differs), which would bias the comparison.

#include "core/Types.hpp"
#include "numerics/neighbours/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace mps::numerics::neighbourRows {

// Below this many particles a search runs on one thread: starting threads would cost more
// than they save, and waiting threads spin on a loaded machine.
inline constexpr std::size_t parallelMinimumParticles = 4096;

inline int threadCount()
{
#ifdef _OPENMP
    return omp_get_num_threads();
#else
    return 1;
#endif
}

inline int maxThreadCount()
{
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

inline int threadIndex()
{
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

// Every strategy measures distance with this one expression, so that all of them (and the
// brute force) agree bit for bit on which pairs satisfy r2 < radius2.
template <int Dim>
inline scalar distanceSquared(const scalar* a, const scalar* b)
{
    scalar r2 = 0;
    for (int c = 0; c < Dim; ++c) {
        const scalar d = b[c] - a[c];
        r2 += d * d;
    }
    return r2;
}

// Positions copied in sorted order, Dim components each, so that searches read memory
// contiguously cell by cell.
template <int Dim>
void gatherSorted(std::span<const Vector> positions, std::span<const std::uint32_t> order,
                  std::vector<scalar>& sorted)
{
    sorted.resize(order.size() * Dim);
#pragma omp parallel for schedule(static) if (order.size() >= parallelMinimumParticles)
    for (std::size_t s = 0; s < order.size(); ++s) {
        for (int c = 0; c < Dim; ++c) {
            sorted[Dim * s + c] = positions[order[s]][c];
        }
    }
}

inline void prefixSum(std::vector<std::size_t>& offsets)
{
    for (std::size_t i = 1; i < offsets.size(); ++i) {
        offsets[i] += offsets[i - 1];
    }
}

// Partners found without a branch per test: every tested particle is written at the end
// and only the closer ones advance it (a third to two thirds of the tests fail, in no
// predictable order, so a branch would mispredict often). KeepR2: the squared distances
// are kept beside them.
// One per thread, each on cache lines of its own: with two buffers on one line, one
// thread's size update every row evicted the other's vector pointers, and the refinement of
// the damBreak tutorial took as long on two threads as on one.
template <bool KeepR2>
struct alignas(64) PartnerBuffer {
    std::vector<std::uint32_t> partners;
    std::vector<scalar> r2;
    std::size_t size = 0;

    // Room for `more` entries beyond size.
    void reserveMore(std::size_t more)
    {
        const std::size_t needed = size + more;
        if (partners.size() < needed) {
            partners.resize(2 * needed);
            if constexpr (KeepR2) {
                r2.resize(2 * needed);
            }
        }
    }
};

// Appends the sorted particles partnerOf(k), k < count, other than s, that are closer to s
// than the cut-off.
template <int Dim, bool KeepR2, class PartnerOf>
void appendCloserOf(PartnerBuffer<KeepR2>& buffer, const scalar* sorted, std::size_t s, std::size_t count,
                    const PartnerOf& partnerOf, scalar cutoff2)
{
    buffer.reserveMore(count);
    std::uint32_t* partners = buffer.partners.data();
    scalar* r2s = buffer.r2.data();
    const scalar* a = sorted + Dim * s;
    std::size_t size = buffer.size;
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t b = partnerOf(k);
        const scalar r2 = distanceSquared<Dim>(a, sorted + Dim * b);
        partners[size] = static_cast<std::uint32_t>(b);
        if constexpr (KeepR2) {
            r2s[size] = r2;
        }
        size += (r2 < cutoff2) & (b != s);
    }
    buffer.size = size;
}

// ... among the consecutive sorted particles [begin, end) (a stencil run).
template <int Dim, bool KeepR2>
void appendCloser(PartnerBuffer<KeepR2>& buffer, const scalar* sorted, std::size_t s, std::size_t begin,
                  std::size_t end, scalar cutoff2)
{
    appendCloserOf<Dim>(buffer, sorted, s, end - begin, [begin](std::size_t k) { return begin + k; }, cutoff2);
}

// ... among the candidates row[0 .. length) (a row of a Verlet list).
template <int Dim, bool KeepR2>
void appendCloserAmong(PartnerBuffer<KeepR2>& buffer, const scalar* sorted, std::size_t s,
                       const std::uint32_t* row, std::size_t length, scalar cutoff2)
{
    appendCloserOf<Dim>(buffer, sorted, s, length, [row](std::size_t k) { return row[k]; }, cutoff2);
}

// out[k] = sqrt(in[k]), two at a time where SSE2 is there: the compiler does not vectorise
// std::sqrt, which may set errno. Square roots are correctly rounded, so the result is the
// same bit for bit either way.
inline void squareRoots(const scalar* in, scalar* out, std::size_t count)
{
    std::size_t k = 0;
#ifdef __SSE2__
    for (; k + 2 <= count; k += 2) {
        _mm_storeu_pd(out + k, _mm_sqrt_pd(_mm_loadu_pd(in + k)));
    }
#endif
    for (; k < count; ++k) {
        out[k] = std::sqrt(in[k]);
    }
}

template <class ForEach>
void buildOwnRows(NeighbourList& list, std::span<const std::uint32_t> order, const ForEach& forEach)
{
    const std::size_t n = order.size();
    list.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(static) if (n >= parallelMinimumParticles)
    for (std::size_t s = 0; s < n; ++s) {
        std::size_t count = 0;
        forEach(s, [&](std::size_t, scalar) { ++count; });
        list.offsets[order[s] + 1] = count;
    }
    prefixSum(list.offsets);
    list.indices.resize(list.offsets[n]);
    list.distances.resize(list.offsets[n]);
#pragma omp parallel for schedule(static) if (n >= parallelMinimumParticles)
    for (std::size_t s = 0; s < n; ++s) {
        std::size_t place = list.offsets[order[s]];
        forEach(s, [&](std::size_t b, scalar r2) {
            list.indices[place] = order[b];
            list.distances[place] = std::sqrt(r2);
            ++place;
        });
    }
}

// Rows of sorted indices, both directions: a Verlet list.
struct CandidateRows {
    std::vector<std::size_t> offsets;
    std::vector<std::uint32_t> entries;
};

// Rows of a full Verlet list refined to the neighbour list: each particle measures its own
// candidates. Each thread keeps the rows of its particles in its buffer in one pass (a
// count pass first measured slower: it repeats every test), then copies them into place
// with the partners' particle indices and the square roots. buffers: one per thread, kept
// between calls.
template <int Dim>
void refineOwnRows(NeighbourList& list, std::span<const std::uint32_t> order, const scalar* sorted,
                   const CandidateRows& candidates, scalar radius2, std::vector<PartnerBuffer<true>>& buffers)
{
    const std::size_t n = order.size();
    list.offsets.assign(n + 1, 0);
    std::size_t* offsets = list.offsets.data();
    const std::size_t* rowBegin = candidates.offsets.data();
    const std::uint32_t* partners = candidates.entries.data();
    buffers.resize(static_cast<std::size_t>(maxThreadCount()));
#pragma omp parallel if (n >= parallelMinimumParticles)
    {
        const auto threads = static_cast<std::size_t>(threadCount());
        const auto thread = static_cast<std::size_t>(threadIndex());
        const std::size_t begin = n * thread / threads;
        const std::size_t end = n * (thread + 1) / threads;
        PartnerBuffer<true>& buffer = buffers[thread];
        buffer.size = 0;
        for (std::size_t s = begin; s < end; ++s) {
            const std::size_t before = buffer.size;
            appendCloserAmong<Dim>(buffer, sorted, s, partners + rowBegin[s], rowBegin[s + 1] - rowBegin[s], radius2);
            offsets[order[s] + 1] = buffer.size - before;
        }
#pragma omp barrier
#pragma omp single
        {
            prefixSum(list.offsets);
            list.indices.resize(offsets[n]);
            list.distances.resize(offsets[n]);
        }
        std::uint32_t* indices = list.indices.data();
        scalar* distances = list.distances.data();
        const std::uint32_t* kept = buffer.partners.data();
        const scalar* keptR2 = buffer.r2.data();
        std::size_t k = 0;
        for (std::size_t s = begin; s < end; ++s) {
            const std::size_t place = offsets[order[s]];
            const std::size_t count = offsets[order[s] + 1] - place;
            for (std::size_t j = 0; j < count; ++j) {
                indices[place + j] = order[kept[k + j]];
            }
            squareRoots(keptR2 + k, distances + place, count);
            k += count;
        }
    }
}

// KeepR2: the output is the neighbour list (rows in the caller's particle order, order[s]
// for sorted s, with distances); otherwise a Verlet list (rows and entries in sorted order).
template <bool KeepR2>
class SymmetricRowBuilder {
public:
    using Rows = std::conditional_t<KeepR2, NeighbourList, CandidateRows>;

    // The rows from pairs found once: appendUpper(s, buffer) appends the partners b > s of
    // sorted particle s only (appendCloser), all below reachEnd(s), which does not decrease
    // with s. The distance of a pair is computed once and written to both rows.
    template <class AppendUpper, class ReachEnd>
    void build(Rows& rows, std::span<const std::uint32_t> order, const AppendUpper& appendUpper,
               const ReachEnd& reachEnd)
    {
        const std::size_t n = order.size();
        std::vector<std::size_t>& offsets = rows.offsets;
        const auto rowOf = [&](std::size_t s) -> std::size_t {
            if constexpr (KeepR2) {
                return order[s];
            } else {
                return s;
            }
        };
        offsets.assign(n + 1, 0);
        upperCount_.resize(n);
        upperCursor_.resize(n);
        windows_.resize(static_cast<std::size_t>(maxThreadCount()));

#pragma omp parallel if (n >= parallelMinimumParticles)
        {
            const auto threads = static_cast<std::size_t>(threadCount());
            const auto thread = static_cast<std::size_t>(threadIndex());
            const std::size_t begin = n * thread / threads;
            const std::size_t end = n * (thread + 1) / threads;
            Window& own = windows_[thread];
            own.begin = begin;
            own.end = end > begin ? std::max(end, reachEnd(end - 1)) : begin;
            own.lower.assign(own.end - own.begin, 0);
            own.pairs.size = 0;

            // Find the pairs once, keep them, and count the entries of both rows.
            for (std::size_t s = begin; s < end; ++s) {
                const std::size_t before = own.pairs.size;
                appendUpper(s, own.pairs);
                const std::uint32_t* partners = own.pairs.partners.data();
                std::size_t* lower = own.lower.data();
                for (std::size_t k = before; k < own.pairs.size; ++k) {
                    ++lower[partners[k] - begin];
                }
                upperCount_[s] = static_cast<std::uint32_t>(own.pairs.size - before);
            }
#pragma omp barrier
            for (std::size_t s = begin; s < end; ++s) {
                std::size_t count = upperCount_[s];
                for (std::size_t t = 0; t < threads; ++t) {
                    if (windows_[t].contains(s)) {
                        count += windows_[t].lower[s - windows_[t].begin];
                    }
                }
                offsets[rowOf(s) + 1] = count;
            }
#pragma omp barrier
#pragma omp single
            {
                prefixSum(offsets);
                if constexpr (KeepR2) {
                    rows.indices.resize(offsets[n]);
                    rows.distances.resize(offsets[n]);
                } else {
                    rows.entries.resize(offsets[n]);
                }
            }
            // Each thread's lower entries of row s follow those of the threads before it;
            // the counts become fill cursors.
            for (std::size_t s = begin; s < end; ++s) {
                std::size_t place = offsets[rowOf(s)];
                for (std::size_t t = 0; t < threads; ++t) {
                    Window& window = windows_[t];
                    if (window.contains(s)) {
                        const std::size_t count = window.lower[s - window.begin];
                        window.lower[s - window.begin] = place;
                        place += count;
                    }
                }
                upperCursor_[s] = place;
            }
#pragma omp barrier
            const std::uint32_t* partners = own.pairs.partners.data();
            const scalar* r2s = own.pairs.r2.data();
            std::size_t* lower = own.lower.data();
            std::uint32_t* indices = nullptr;
            scalar* distances = nullptr;
            if constexpr (KeepR2) {
                indices = rows.indices.data();
                distances = rows.distances.data();
            } else {
                indices = rows.entries.data();
            }
            // Per sorted particle: its upper partners into its own row (contiguous), then
            // itself into each partner's row (scattered, but within the window).
            std::size_t k = 0;
            for (std::size_t s = begin; s < end; ++s) {
                const std::size_t above = upperCursor_[s];
                const std::size_t count = upperCount_[s];
                const std::uint32_t* upper = partners + k;
                const std::uint32_t self = static_cast<std::uint32_t>(rowOf(s));
                if constexpr (KeepR2) {
                    for (std::size_t j = 0; j < count; ++j) {
                        indices[above + j] = order[upper[j]];
                    }
                    squareRoots(r2s + k, distances + above, count);
                } else {
                    std::copy_n(upper, count, indices + above);
                }
                for (std::size_t j = 0; j < count; ++j) {
                    const std::size_t below = lower[upper[j] - begin]++;
                    indices[below] = self;
                    if constexpr (KeepR2) {
                        distances[below] = distances[above + j];
                    }
                }
                k += count;
            }
        }
    }

private:
    struct Window {
        std::size_t begin = 0;
        std::size_t end = 0;
        // Counts of lower partners per sorted particle, then the fill cursors.
        std::vector<std::size_t> lower;
        // The pairs this thread found: upper partners in the order found (with their r2).
        PartnerBuffer<KeepR2> pairs;
        bool contains(std::size_t s) const { return s >= begin && s < end; }
    };
    std::vector<std::uint32_t> upperCount_;
    std::vector<std::size_t> upperCursor_;
    std::vector<Window> windows_;
};

class CandidateRowBuilder {
public:
    // append(s, buffer) appends every candidate of sorted particle s to buffer (appendCloser).
    template <class Append>
    void build(std::size_t n, CandidateRows& rows, const Append& append)
    {
        std::vector<std::size_t>& offsets = rows.offsets;
        offsets.assign(n + 1, 0);
        buffers_.resize(static_cast<std::size_t>(maxThreadCount()));
#pragma omp parallel if (n >= parallelMinimumParticles)
        {
            const auto threads = static_cast<std::size_t>(threadCount());
            const auto thread = static_cast<std::size_t>(threadIndex());
            const std::size_t begin = n * thread / threads;
            const std::size_t end = n * (thread + 1) / threads;
            PartnerBuffer<false>& buffer = buffers_[thread];
            buffer.size = 0;
            for (std::size_t s = begin; s < end; ++s) {
                const std::size_t before = buffer.size;
                append(s, buffer);
                offsets[s + 1] = buffer.size - before;
            }
#pragma omp barrier
#pragma omp single
            {
                prefixSum(offsets);
                rows.entries.resize(offsets[n]);
            }
            std::copy_n(buffer.partners.begin(), buffer.size,
                        rows.entries.begin() + static_cast<std::ptrdiff_t>(offsets[begin]));
        }
    }

private:
    std::vector<PartnerBuffer<false>> buffers_;
};

} // namespace mps::numerics::neighbourRows
