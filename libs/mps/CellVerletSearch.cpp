#include "mps/CellVerletSearch.hpp"

namespace mps {

CellVerletSearch::CellVerletSearch(const NeighbourSearchSettings& settings)
    : NeighbourSearch(settings), skin_(settings.dimension, settings.skin)
{
    checkSettings("cellVerlet", settings, false, true);
}

void CellVerletSearch::update(std::span<const Vector> positions)
{
    ++statistics_.updates;
    if (settings_.dimension == 2) {
        if (skin_.exceeded(positions)) {
            buildCandidates<2>(positions);
        }
        refine<2>(positions);
    } else {
        if (skin_.exceeded(positions)) {
            buildCandidates<3>(positions);
        }
        refine<3>(positions);
    }
}

std::vector<std::size_t> CellVerletSearch::cellOrder(std::span<const Vector> positions) const
{
    const scalar cutoff = settings_.radius + settings_.skin;
    return cellGridOrder(positions, settings_.dimension, cutoff * (1 + cellSizeMargin));
}

template <int Dim>
void CellVerletSearch::buildCandidates(std::span<const Vector> positions)
{
    const scalar cutoff = (settings_.radius + settings_.skin) * (1 + candidateCutoffMargin);
    {
        ++statistics_.cellBuilds;
        NeighbourSearchTimer timer(statistics_.cellBuildSeconds);
        grid_.build(positions, Dim, cutoff * (1 + cellSizeMargin), cutoff);
        neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    }
    ++statistics_.verletBuilds;
    NeighbourSearchTimer timer(statistics_.verletBuildSeconds);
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
    skin_.reset(positions);
}

template <int Dim>
void CellVerletSearch::refine(std::span<const Vector> positions)
{
    ++statistics_.listBuilds;
    NeighbourSearchTimer timer(statistics_.listBuildSeconds);
    neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    const scalar radius2 = settings_.radius * settings_.radius;
    const scalar* x = sorted_.data();
    neighbourRows::buildOwnRows(list_, grid_.order(), [&](std::size_t s, auto&& emit) {
        for (std::size_t k = candidateOffsets_[s]; k < candidateOffsets_[s + 1]; ++k) {
            const std::size_t b = candidates_[k];
            const scalar r2 = neighbourRows::distanceSquared<Dim>(x + Dim * s, x + Dim * b);
            if (r2 < radius2) {
                emit(b, r2);
            }
        }
    });
}

} // namespace mps
