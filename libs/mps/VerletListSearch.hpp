#pragma once
// Description
//     What the two Verlet-list strategies share: a list of candidates within
//     radius + skin, built from a cell grid and kept until some particle has moved more
//     than skin/2 since the build; every update refines the neighbours from the candidates.
//     The strategies differ in the cell side, in how they find the candidates and in what
//     they keep (cellVerlet: every pair from both sides in the 3x3 big cells, full rows,
//     each particle refined from its own row; smallCellVerlet: each pair once in the
//     higher-numbered small cells, kept once and refined once).

#include "mps/CellGrid.hpp"
#include "mps/NeighbourSearch.hpp"
#include "mps/NeighbourSearchSkin.hpp"

#include <cstdint>
#include <vector>

namespace mps {

class VerletListSearch : public NeighbourSearch {
public:
    void update(std::span<const Vector> positions) final;
    std::vector<std::size_t> cellOrder(std::span<const Vector> positions) const final;

protected:
    VerletListSearch(const NeighbourSearchSettings& settings, scalar cellSide);

    // Fills candidateOffsets_ and candidates_ (rows of sorted indices) from grid_ and
    // sorted_, with the pairs closer than `cutoff`.
    virtual void findCandidates(scalar cutoff) = 0;
    // Fills list_ with the candidates closer than the radius; sorted_ holds the positions
    // of this update in the cell order of the last build.
    virtual void refineCandidates() = 0;

    CellGrid grid_;
    std::vector<scalar> sorted_;  // positions in the cell order of the last build
    std::vector<std::size_t> candidateOffsets_;
    std::vector<std::uint32_t> candidates_;

private:
    void buildCandidates(std::span<const Vector> positions);
    void gatherPositions(std::span<const Vector> positions);

    scalar cellSide_;
    NeighbourSearchSkin skin_;
};

} // namespace mps
