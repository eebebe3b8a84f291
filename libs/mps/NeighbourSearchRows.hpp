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
//                             particles with nothing shared (the search runs twice rather
//                             than buffering what it finds)
//       refineOwnRows         buildOwnRows from a full Verlet list
//       SymmetricRowBuilder   each pair is found once, from its lower sorted index, kept in
//                             the thread's pair buffer and written to both rows. Threads own
//                             contiguous ranges of sorted particles; the lower half of a row
//                             (partners below it) is counted per thread in a window of the
//                             sorted indices the thread's stencils reach, so the fill pass
//                             writes to disjoint places. Rows are: partners below in
//                             ascending sorted order, then partners above in search order,
//                             whatever the thread count. buildSymmetricList makes the
//                             neighbour list with it, buildSymmetricCandidates a Verlet list.
//       CandidateRowBuilder   rows in sorted order (a Verlet list), appended by each thread to
//                             its own buffer in one pass and then concatenated

#include "core/Types.hpp"
#include "mps/NeighbourList.hpp"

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

// Rows of a full Verlet list (sorted indices, both directions) refined to the neighbour
// list: each particle measures its own candidates, so rows are filled independently.
template <int Dim>
void refineOwnRows(NeighbourList& list, std::span<const std::uint32_t> order, const scalar* sorted,
                   std::span<const std::size_t> candidateOffsets,
                   std::span<const std::uint32_t> candidates, scalar radius2)
{
    buildOwnRows(list, order, [&](std::size_t s, auto&& emit) {
        for (std::size_t k = candidateOffsets[s]; k < candidateOffsets[s + 1]; ++k) {
            const std::size_t b = candidates[k];
            const scalar r2 = distanceSquared<Dim>(sorted + Dim * s, sorted + Dim * b);
            if (r2 < radius2) {
                emit(b, r2);
            }
        }
    });
}

// What a Verlet list stores beside each partner: nothing.
struct NoValue {};

// Value: what each entry carries beside its partner (a distance, or NoValue), kept in the
// pair buffers only when it is not empty.
template <class Value>
class SymmetricRowBuilder {
public:
    // Assembles rows from pairs found once. forEachUpper(s, emit) calls emit(b, r2) for
    // partners b > s only, all below reachEnd(s) (non-decreasing in s); rowOf(s) is the row
    // of sorted particle s; resize(total) sizes the output; write(place, partner, value)
    // stores one entry, value = valueOf(r2) computed once per pair.
    template <class ForEachUpper, class ReachEnd, class RowOf, class Resize, class ValueOf, class Write>
    void build(std::size_t n, std::vector<std::size_t>& offsets, const ForEachUpper& forEachUpper,
               const ReachEnd& reachEnd, const RowOf& rowOf, const Resize& resize,
               const ValueOf& valueOf, const Write& write)
    {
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
            own.partners.clear();
            own.values.clear();

            // Find the pairs once, keep them, and count the entries of both rows.
            for (std::size_t s = begin; s < end; ++s) {
                const std::size_t before = own.partners.size();
                forEachUpper(s, [&](std::size_t b, scalar r2) {
                    own.partners.push_back(static_cast<std::uint32_t>(b));
                    if constexpr (!std::is_empty_v<Value>) {
                        own.values.push_back(valueOf(r2));
                    }
                    ++own.lower[b - own.begin];
                });
                upperCount_[s] = static_cast<std::uint32_t>(own.partners.size() - before);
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
                resize(offsets[n]);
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
            std::size_t k = 0;
            for (std::size_t s = begin; s < end; ++s) {
                std::size_t above = upperCursor_[s];
                for (const std::size_t kEnd = k + upperCount_[s]; k < kEnd; ++k) {
                    const std::uint32_t b = own.partners[k];
                    Value value{};
                    if constexpr (!std::is_empty_v<Value>) {
                        value = own.values[k];
                    }
                    write(above++, b, value);
                    write(own.lower[b - own.begin]++, s, value);
                }
            }
        }
    }

private:
    struct Window {
        std::size_t begin = 0;
        std::size_t end = 0;
        // Counts of lower partners per sorted particle, then the fill cursors.
        std::vector<std::size_t> lower;
        // The pairs this thread found (upper partners, in the order found) and their values.
        std::vector<std::uint32_t> partners;
        std::vector<Value> values;
        bool contains(std::size_t s) const { return s >= begin && s < end; }
    };
    std::vector<std::uint32_t> upperCount_;
    std::vector<std::size_t> upperCursor_;
    std::vector<Window> windows_;
};

// The neighbour list from pairs found once, rows in the caller's particle order.
template <class ForEachUpper, class ReachEnd>
void buildSymmetricList(SymmetricRowBuilder<scalar>& builder, NeighbourList& list,
                        std::span<const std::uint32_t> order, const ForEachUpper& forEachUpper,
                        const ReachEnd& reachEnd)
{
    builder.build(
        order.size(), list.offsets, forEachUpper, reachEnd, [&](std::size_t s) { return order[s]; },
        [&](std::size_t total) {
            list.indices.resize(total);
            list.distances.resize(total);
        },
        [](scalar r2) { return std::sqrt(r2); },
        [&](std::size_t place, std::size_t partner, scalar r) {
            list.indices[place] = order[partner];
            list.distances[place] = r;
        });
}

// A full Verlet list (rows and entries in sorted indices) from pairs found once.
template <class ForEachUpper, class ReachEnd>
void buildSymmetricCandidates(SymmetricRowBuilder<NoValue>& builder, std::size_t n,
                              std::vector<std::size_t>& offsets, std::vector<std::uint32_t>& candidates,
                              const ForEachUpper& forEachUpper, const ReachEnd& reachEnd)
{
    builder.build(
        n, offsets, forEachUpper, reachEnd, [](std::size_t s) { return s; },
        [&](std::size_t total) { candidates.resize(total); }, [](scalar) { return NoValue{}; },
        [&](std::size_t place, std::size_t partner, NoValue) {
            candidates[place] = static_cast<std::uint32_t>(partner);
        });
}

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
