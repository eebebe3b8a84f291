#include "mps/SmallCellVerletSearch.hpp"

namespace mps {

SmallCellVerletSearch::SmallCellVerletSearch(const NeighbourSearchSettings& settings)
    : NeighbourSearch(settings), skin_(settings.dimension, settings.skin)
{
    checkSettings("smallCellVerlet", settings, true, true);
}

void SmallCellVerletSearch::update(std::span<const Vector> positions)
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

std::vector<std::size_t> SmallCellVerletSearch::cellOrder(std::span<const Vector> positions) const
{
    return cellGridOrder(positions, settings_.dimension, settings_.l0 * (1 + cellSizeMargin));
}

template <int Dim>
void SmallCellVerletSearch::buildCandidates(std::span<const Vector> positions)
{
    const scalar cutoff = (settings_.radius + settings_.skin) * (1 + candidateCutoffMargin);
    {
        ++statistics_.cellBuilds;
        NeighbourSearchTimer timer(statistics_.cellBuildSeconds);
        grid_.build(positions, Dim, settings_.l0 * (1 + cellSizeMargin), cutoff);
        neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    }
    ++statistics_.verletBuilds;
    NeighbourSearchTimer timer(statistics_.verletBuildSeconds);
    const scalar cutoff2 = cutoff * cutoff;
    const scalar* x = sorted_.data();
    candidateBuilder_.build(grid_.particleCount(), candidateOffsets_, candidates_,
                            [&](std::size_t s, auto&& emit) {
        grid_.forEachAbove(s, [&](std::size_t b) {
            if (neighbourRows::distanceSquared<Dim>(x + Dim * s, x + Dim * b) < cutoff2) {
                emit(b);
            }
        });
    });
    skin_.reset(positions);
}

template <int Dim>
void SmallCellVerletSearch::refine(std::span<const Vector> positions)
{
    ++statistics_.listBuilds;
    NeighbourSearchTimer timer(statistics_.listBuildSeconds);
    neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    const scalar radius2 = settings_.radius * settings_.radius;
    const scalar* x = sorted_.data();
    rowBuilder_.build(
        list_, grid_.order(),
        [&](std::size_t s, auto&& emit) {
            for (std::size_t k = candidateOffsets_[s]; k < candidateOffsets_[s + 1]; ++k) {
                const std::size_t b = candidates_[k];
                const scalar r2 = neighbourRows::distanceSquared<Dim>(x + Dim * s, x + Dim * b);
                if (r2 < radius2) {
                    emit(b, r2);
                }
            }
        },
        [&](std::size_t s) { return grid_.reachEnd(s); });
}

} // namespace mps
