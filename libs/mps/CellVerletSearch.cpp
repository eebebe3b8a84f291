#include "mps/CellVerletSearch.hpp"

namespace mps {

CellVerletSearch::CellVerletSearch(const NeighbourSearchSettings& settings)
    : VerletListSearch(settings, (settings.radius + settings.skin) * (1 + candidateCutoffMargin))
{
    checkSettings("cellVerlet", settings, false, true);
}

void CellVerletSearch::findCandidates(scalar cutoff)
{
    if (settings_.dimension == 2) {
        findCandidatesIn<2>(cutoff);
    } else {
        findCandidatesIn<3>(cutoff);
    }
}

template <int Dim> void CellVerletSearch::findCandidatesIn(scalar cutoff)
{
    const scalar cutoff2 = cutoff * cutoff;
    const scalar* x = sorted_.data();
    candidateBuilder_.build(grid_.particleCount(), candidateOffsets_, candidates_,
                            [&](std::size_t s, auto&& emit) {
        grid_.forEachAround(s, [&](std::size_t b) {
            if (neighbourRows::distanceSquared<Dim>(x + Dim * s, x + Dim * b) < cutoff2 && b != s) {
                emit(b);
            }
        });
    });
}

} // namespace mps
