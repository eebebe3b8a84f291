#pragma once
// Description
//     The traditional combination (Sun et al., section 4.2): cells of side radius + skin
//     (5 l0 for the Laplacian's re = 4 l0 with a skin of l0) build a Verlet list of the
//     candidates within radius + skin from the 3x3 (3x3x3) cells around each particle,
//     each pair from both sides; every update refines the neighbours from that list. The
//     list is rebuilt when some particle has moved more than skin/2 since it was built.
//
// Usage (system/mpsSchemes)
//     neighbourSearch  cellVerlet;
//     neighbourSearchCoeffs { skin 1; }   // in units of l0

#include "mps/CellGrid.hpp"
#include "mps/NeighbourSearch.hpp"
#include "mps/NeighbourSearchRows.hpp"
#include "mps/NeighbourSearchSkin.hpp"

#include <cstdint>
#include <vector>

namespace mps {

class CellVerletSearch final : public NeighbourSearch {
public:
    explicit CellVerletSearch(const NeighbourSearchSettings& settings);

    void update(std::span<const Vector> positions) override;
    std::vector<std::size_t> cellOrder(std::span<const Vector> positions) const override;

private:
    template <int Dim> void buildCandidates(std::span<const Vector> positions);
    template <int Dim> void refine(std::span<const Vector> positions);

    NeighbourSearchSkin skin_;
    CellGrid grid_;
    std::vector<scalar> sorted_;  // positions in the cell order of the last build
    // Candidates of each sorted particle (both directions), in sorted indices.
    std::vector<std::size_t> candidateOffsets_;
    std::vector<std::uint32_t> candidates_;
    neighbourRows::CandidateRowBuilder candidateBuilder_;
};

} // namespace mps
