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
    bool rebuild = false;
    {
        // The displacement check is part of every refinement's cost.
        NeighbourSearchTimer timer(statistics_.listBuild, false);
        rebuild = skin_.exceeded(positions);
    }
    if (settings_.dimension == 2) {
        if (rebuild) {
            buildCandidates<2>(positions);
        }
        refine<2>(positions);
    } else {
        if (rebuild) {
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
        NeighbourSearchTimer timer(statistics_.cellBuild);
        grid_.build(positions, Dim, settings_.l0 * (1 + cellSizeMargin), cutoff);
        neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    }
    NeighbourSearchTimer timer(statistics_.verletBuild);
    const scalar cutoff2 = cutoff * cutoff;
    const scalar* x = sorted_.data();
    neighbourRows::buildSymmetricCandidates(
        candidateBuilder_, grid_.particleCount(), candidateOffsets_, candidates_,
        [&](std::size_t s, auto&& emit) {
            grid_.forEachAbove(s, [&](std::size_t b) {
                const scalar r2 = neighbourRows::distanceSquared<Dim>(x + Dim * s, x + Dim * b);
                if (r2 < cutoff2) {
                    emit(b, r2);
                }
            });
        },
        [&](std::size_t s) { return grid_.reachEnd(s); });
    skin_.reset(positions);
}

template <int Dim>
void SmallCellVerletSearch::refine(std::span<const Vector> positions)
{
    NeighbourSearchTimer timer(statistics_.listBuild);
    neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    neighbourRows::refineOwnRows<Dim>(list_, grid_.order(), sorted_.data(), candidateOffsets_, candidates_,
                                      settings_.radius * settings_.radius);
}

} // namespace mps
