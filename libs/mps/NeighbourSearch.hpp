#pragma once
// Description
//     Neighbour search strategies, selected by name in system/mpsSchemes
//     (`neighbourSearch smallCellVerlet;`). A search borrows the positions it is given and
//     never owns or reorders them; it fills a NeighbourList with every pair r_ij < radius.
//       allPairs         brute force, the reference for tests
//       cellLinked       cells of side >= radius, 3^d cells around each particle
//       cellVerlet       cells of side radius + skin build a Verlet list; refined from it
//                        until some particle may have moved more than skin/2
//       smallCellVerlet  the paper's: cells of side l0, each pair checked once, Verlet list
//       smallCellDirect  small cells rebuilt at every update, each pair once, no Verlet list
//
// Usage (system/mpsSchemes)
//     neighbourSearch  smallCellVerlet;
//     neighbourSearchCoeffs { skin 0.5; }   // in units of l0

#include "core/Types.hpp"
#include "mps/NeighbourList.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mps {

struct NeighbourSearchSettings {
    int dimension = 2;
    scalar l0 = 0;
    scalar radius = 0;  // the largest support radius any operator needs
    scalar skin = 0;    // Verlet strategies only: extra reach of the candidate list
};

class NeighbourSearch {
public:
    virtual ~NeighbourSearch() = default;

    // Recomputes the neighbour list for these positions. The number of particles may change
    // between calls (particles leaving the domain are removed); a strategy that keeps state
    // rebuilds it then.
    virtual void update(std::span<const Vector> positions) = 0;

    const NeighbourList& neighbours() const { return list_; }
    const NeighbourSearchSettings& settings() const { return settings_; }

    // A permutation (new index -> old index) that orders particles by cell, so that
    // neighbours are close in memory; the caller applies it to every field, then the next
    // update rebuilds.
    virtual std::vector<std::size_t> cellOrder(std::span<const Vector> positions) const;

    static std::unique_ptr<NeighbourSearch> New(const std::string& name,
                                                const NeighbourSearchSettings& settings);
    static std::vector<std::string> names();

protected:
    explicit NeighbourSearch(const NeighbourSearchSettings& settings) : settings_(settings) {}

    NeighbourSearchSettings settings_;
    NeighbourList list_;
};

} // namespace mps
