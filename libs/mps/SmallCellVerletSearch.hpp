#pragma once
// Description
//     The neighbour search of Sun, Djidjeli, Xing, Cheng & Javed, "Some modifications of
//     MPS method for incompressible free surface flow" (section 4.2): cells of side l0
//     instead of radius + skin, so the Verlet candidates within radius + skin are sought
//     only in the small cells that can hold one (about 4/9 of the 3x3 big cells' area);
//     and each pair is checked once: cells are visited in number order (rows bottom to
//     top), only the cells of higher number in that neighbourhood are searched, and pairs
//     within a cell once (about 2/9 of the traditional area overall); a found pair enters
//     both particles' Verlet lists. Every update refines each particle's neighbours from
//     its own list, as the paper does (refining each pair once from a half list measured
//     slower: writing the other half of the rows scatters over memory). The list is
//     rebuilt when some particle has moved more than skin/2 since it was built.
//
// Usage (system/mpsSchemes)
//     neighbourSearch  smallCellVerlet;
//     neighbourSearchCoeffs { skin 1; }   // in units of l0

#include "mps/CellGrid.hpp"
#include "mps/NeighbourSearch.hpp"
#include "mps/NeighbourSearchRows.hpp"
#include "mps/NeighbourSearchSkin.hpp"

#include <cstdint>
#include <vector>

namespace mps {

class SmallCellVerletSearch final : public NeighbourSearch {
public:
    explicit SmallCellVerletSearch(const NeighbourSearchSettings& settings);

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
    neighbourRows::SymmetricRowBuilder<neighbourRows::NoValue> candidateBuilder_;
};

} // namespace mps
