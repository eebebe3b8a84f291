#pragma once
// Description
//     Race-free, deterministic assembly of the compressed rows a neighbour search produces,
//     shared by the strategies. A search is described by a callable
//         forEach(s, emit)   calls emit(b, r2) for every partner b of sorted particle s
//     in the cell order of a CellGrid (sorted indices); the rows are written in the caller's
//     particle order through order[] (sorted index -> particle index).
//
//       buildOwnRows          each particle finds all its partners itself (both directions):
//                             a count pass, a prefix sum and a fill pass, in parallel over
//                             particles with nothing shared
//       SymmetricRowBuilder   each pair is found once, from its lower sorted index, and
//                             written to both rows. Threads own contiguous ranges of sorted
//                             particles; the lower half of a row (partners below it) is
//                             counted per thread in a window of the sorted indices the
//                             thread's stencils reach, so the fill pass writes to disjoint
//                             places. Rows are: partners below in ascending sorted order,
//                             then partners above in search order, whatever the thread count.
//       CandidateRowBuilder   rows in sorted order (a Verlet list), appended by each thread to
//                             its own buffer in one pass and then concatenated
//
//     The searches run twice in the first two (count, then fill) rather than buffering
//     pairs: distances are cheap to recompute and the neighbour list is the only big array.

#include "core/Types.hpp"
#include "mps/NeighbourList.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mps::neighbourRows {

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

class SymmetricRowBuilder {
public:
    // forEachUpper(s, emit) emits only partners b > s; reachEnd(s) bounds them: b < reachEnd(s),
    // non-decreasing in s.
    template <class ForEachUpper, class ReachEnd>
    void build(NeighbourList& list, std::span<const std::uint32_t> order,
               const ForEachUpper& forEachUpper, const ReachEnd& reachEnd)
    {
        const std::size_t n = order.size();
        list.offsets.assign(n + 1, 0);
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

            for (std::size_t s = begin; s < end; ++s) {
                std::size_t count = 0;
                forEachUpper(s, [&](std::size_t b, scalar) {
                    ++count;
                    ++own.lower[b - own.begin];
                });
                upperCursor_[s] = count;
            }
#pragma omp barrier
            for (std::size_t s = begin; s < end; ++s) {
                std::size_t count = upperCursor_[s];
                for (std::size_t t = 0; t < threads; ++t) {
                    if (windows_[t].contains(s)) {
                        count += windows_[t].lower[s - windows_[t].begin];
                    }
                }
                list.offsets[order[s] + 1] = count;
            }
#pragma omp barrier
#pragma omp single
            {
                prefixSum(list.offsets);
                list.indices.resize(list.offsets[n]);
                list.distances.resize(list.offsets[n]);
            }
            // Each thread's lower entries of row s follow those of the threads before it.
            for (std::size_t s = begin; s < end; ++s) {
                std::size_t place = list.offsets[order[s]];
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
            for (std::size_t s = begin; s < end; ++s) {
                const std::uint32_t self = order[s];
                forEachUpper(s, [&](std::size_t b, scalar r2) {
                    const scalar r = std::sqrt(r2);
                    const std::size_t above = upperCursor_[s]++;
                    list.indices[above] = order[b];
                    list.distances[above] = r;
                    const std::size_t below = own.lower[b - own.begin]++;
                    list.indices[below] = self;
                    list.distances[below] = r;
                });
            }
        }
    }

private:
    struct Window {
        std::size_t begin = 0;
        std::size_t end = 0;
        // Counts of lower partners per sorted particle, then the fill cursors.
        std::vector<std::size_t> lower;
        bool contains(std::size_t s) const { return s >= begin && s < end; }
    };
    std::vector<std::size_t> upperCursor_;
    std::vector<Window> windows_;
};

class CandidateRowBuilder {
public:
    // forEach(s, emit) calls emit(b) for every candidate b of sorted particle s.
    template <class ForEach>
    void build(std::size_t n, std::vector<std::size_t>& offsets, std::vector<std::uint32_t>& entries,
               const ForEach& forEach)
    {
        offsets.assign(n + 1, 0);
        buffers_.resize(static_cast<std::size_t>(maxThreadCount()));
#pragma omp parallel if (n >= parallelMinimumParticles)
        {
            const auto threads = static_cast<std::size_t>(threadCount());
            const auto thread = static_cast<std::size_t>(threadIndex());
            const std::size_t begin = n * thread / threads;
            const std::size_t end = n * (thread + 1) / threads;
            std::vector<std::uint32_t>& buffer = buffers_[thread];
            buffer.clear();
            for (std::size_t s = begin; s < end; ++s) {
                const std::size_t before = buffer.size();
                forEach(s, [&](std::size_t b) { buffer.push_back(static_cast<std::uint32_t>(b)); });
                offsets[s + 1] = buffer.size() - before;
            }
#pragma omp barrier
#pragma omp single
            {
                prefixSum(offsets);
                entries.resize(offsets[n]);
            }
            std::copy(buffer.begin(), buffer.end(), entries.begin() + static_cast<std::ptrdiff_t>(offsets[begin]));
        }
    }

private:
    std::vector<std::vector<std::uint32_t>> buffers_;
};

} // namespace mps::neighbourRows
