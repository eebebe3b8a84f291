#pragma once
// Description
//     The subdomains of a parallel run, one per process, as system/decomposeParDict asks
//     (OpenFOAM's dictionary): boxes that tile space, so every point has exactly one owner
//     (each box holds its lower faces, not its upper ones; the outer faces of the outer
//     boxes reach to infinity, so particles beyond the domain still have an owner until
//     the solver removes them). Methods:
//       simple              the domain cut into n (nx ny nz) equal boxes, box r at
//                           (r % nx, r / nx % ny, r / (nx ny)); cheap, balanced only when
//                           the particles fill the domain evenly
//       recursiveBisection  the particles cut in two across their longest extent, at the
//                           count that shares them in proportion to the processes on each
//                           side, and each half again until there is one box per process:
//                           equal counts (to one lattice row) for any number of processes
//     Rebalancing (optional, `rebalance`): every `interval` steps, when the largest
//     process's particle count exceeds the mean by more than the fraction `maxImbalance`,
//     the subdomains are cut anew by the method from the particles as they are.
//
// Usage (system/decomposeParDict)
//     numberOfSubdomains  2;
//     method              recursiveBisection;   // simple | recursiveBisection
//     simpleCoeffs        { n (2 1 1); }         // simple only
//     rebalance           { interval 100; maxImbalance 0.1; }   // optional

#include "core/Bounds.hpp"
#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/Types.hpp"

#include <array>
#include <span>
#include <vector>

namespace mps::parallel {

enum class DecompositionMethod { simple, recursiveBisection };

struct DecomposeSettings {
    int subdomains = 1;
    DecompositionMethod method = DecompositionMethod::recursiveBisection;
    std::array<int, 3> n{1, 1, 1};  // simple: boxes along x, y, z
    int rebalanceInterval = 0;      // steps; 0: never
    scalar maxImbalance = 0.1;

    // Reads and checks system/decomposeParDict; `dimension` 2 requires nz = 1.
    static DecomposeSettings read(const Dictionary& dict, int dimension);
    static DecomposeSettings read(const Case& simulationCase, int dimension);
};

class Decomposition {
public:
    Decomposition() = default;
    explicit Decomposition(std::vector<Bounds> boxes) : boxes_(std::move(boxes)) {}

    // `domain` cut into n[0] x n[1] x n[2] equal boxes.
    static Decomposition simple(const Bounds& domain, const std::array<int, 3>& n);
    // `parts` boxes holding equal shares of the points (to the points on a cut).
    static Decomposition recursiveBisection(std::span<const Vector> points, int parts, int dimension);
    // By the settings' method; `domain` for simple, `points` for recursiveBisection.
    static Decomposition make(const DecomposeSettings& settings, const Bounds& domain,
                              std::span<const Vector> points, int dimension);

    int size() const { return static_cast<int>(boxes_.size()); }
    const std::vector<Bounds>& boxes() const { return boxes_; }
    // The box that holds x.
    int owner(const Vector& x) const;
    // Whether x lies closer than `distance` to box `part` (or inside it).
    bool near(int part, const Vector& x, scalar distance) const;

private:
    std::vector<Bounds> boxes_;
};

// The largest count over the mean, minus one: 0 for equal shares.
scalar imbalance(std::span<const std::int64_t> counts);

} // namespace mps::parallel
