#include "mps/SmallCellVerletSearch.hpp"

namespace mps {

SmallCellVerletSearch::SmallCellVerletSearch(const NeighbourSearchSettings& settings)
    : VerletListSearch(settings, settings.l0)
{
    checkSettings("smallCellVerlet", settings, true, true);
}

void SmallCellVerletSearch::findCandidates(scalar cutoff)
{
    if (settings_.dimension == 2) {
        findCandidatesIn<2>(cutoff);
    } else {
        findCandidatesIn<3>(cutoff);
    }
}

void SmallCellVerletSearch::refineCandidates()
{
    if (settings_.dimension == 2) {
        refineCandidatesIn<2>();
    } else {
        refineCandidatesIn<3>();
    }
}

template <int Dim> void SmallCellVerletSearch::findCandidatesIn(scalar cutoff)
{
    const scalar cutoff2 = cutoff * cutoff;
    const scalar* x = sorted_.data();
    candidateBuilder_.build(grid_.particleCount(), candidateOffsets_, candidates_,
                            [&](std::size_t s, neighbourRows::PartnerBuffer<false>& buffer) {
        grid_.forEachRangeAbove(s, [&](std::size_t begin, std::size_t end) {
            neighbourRows::appendCloser<Dim>(buffer, x, s, begin, end, cutoff2);
        });
    });
}

// The candidates of s are all above s and within the stencil of the last build's grid, so
// the grid's reach still bounds them.
template <int Dim> void SmallCellVerletSearch::refineCandidatesIn()
{
    const scalar radius2 = settings_.radius * settings_.radius;
    const scalar* x = sorted_.data();
    rowBuilder_.build(
        list_, grid_.order(),
        [&](std::size_t s, neighbourRows::PartnerBuffer<true>& buffer) {
            const std::size_t begin = candidateOffsets_[s];
            neighbourRows::appendCloserAmong<Dim>(buffer, x, s, candidates_.data() + begin,
                                                  candidateOffsets_[s + 1] - begin, radius2);
        },
        [&](std::size_t s) { return grid_.reachEnd(s); });
}

} // namespace mps
