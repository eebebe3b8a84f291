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
        NeighbourSearchTimer timer(statistics_.cellBuild);
        grid_.build(positions, Dim, cutoff * (1 + cellSizeMargin), cutoff);
        neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    }
    NeighbourSearchTimer timer(statistics_.verletBuild);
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
    NeighbourSearchTimer timer(statistics_.listBuild);
    neighbourRows::gatherSorted<Dim>(positions, grid_.order(), sorted_);
    neighbourRows::refineOwnRows<Dim>(list_, grid_.order(), sorted_.data(), candidateOffsets_, candidates_,
                                      settings_.radius * settings_.radius);
}

} // namespace mps
