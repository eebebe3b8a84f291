#include "post/FluidBodies.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace mps {

namespace {

class UnionFind {
public:
    explicit UnionFind(std::size_t count) : parent_(count) { std::iota(parent_.begin(), parent_.end(), 0); }

    std::size_t root(std::size_t i)
    {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];  // path halving
            i = parent_[i];
        }
        return i;
    }
    void join(std::size_t a, std::size_t b) { parent_[root(a)] = root(b); }

private:
    std::vector<std::size_t> parent_;
};

using CellKey = std::int64_t;

// Packs three cell indices (each well within +-2^20 for any sane domain) into one key.
CellKey cellKey(std::int64_t i, std::int64_t j, std::int64_t k)
{
    constexpr std::int64_t offset = 1 << 20;
    return ((i + offset) << 42) | ((j + offset) << 21) | (k + offset);
}

} // namespace

FluidBodies findFluidBodies(const ParticleFields& particles, int dimension, scalar connectDistance)
{
    if (!(connectDistance > 0)) {
        throw Error("the connection distance of fluid bodies must be positive");
    }
    const auto& position = particles.position();
    const std::size_t count = particles.size();

    auto cellOf = [&](const Vector& x, int d) {
        return static_cast<std::int64_t>(std::floor(x[d] / connectDistance));
    };
    std::unordered_map<CellKey, std::vector<std::size_t>> cells;
    for (std::size_t i = 0; i < count; ++i) {
        if (particles.isFluid(i)) {
            const auto& x = position[i];
            cells[cellKey(cellOf(x, 0), cellOf(x, 1), dimension == 3 ? cellOf(x, 2) : 0)].push_back(i);
        }
    }

    UnionFind sets(count);
    const scalar reach2 = connectDistance * connectDistance;
    const int reachZ = dimension == 3 ? 1 : 0;
    for (std::size_t i = 0; i < count; ++i) {
        if (!particles.isFluid(i)) {
            continue;
        }
        const auto& x = position[i];
        const std::int64_t ci = cellOf(x, 0);
        const std::int64_t cj = cellOf(x, 1);
        const std::int64_t ck = dimension == 3 ? cellOf(x, 2) : 0;
        for (int di = -1; di <= 1; ++di) {
            for (int dj = -1; dj <= 1; ++dj) {
                for (int dk = -reachZ; dk <= reachZ; ++dk) {
                    const auto cell = cells.find(cellKey(ci + di, cj + dj, ck + dk));
                    if (cell == cells.end()) {
                        continue;
                    }
                    for (const std::size_t j : cell->second) {
                        if (j > i && (position[j] - x).squaredNorm() < reach2) {
                            sets.join(i, j);
                        }
                    }
                }
            }
        }
    }

    FluidBodies result;
    result.body.assign(count, FluidBodies::none);
    std::unordered_map<std::size_t, std::size_t> bodyOfRoot;
    for (std::size_t i = 0; i < count; ++i) {
        if (!particles.isFluid(i)) {
            continue;
        }
        const auto [entry, added] = bodyOfRoot.try_emplace(sets.root(i), result.sizes.size());
        if (added) {
            result.sizes.push_back(0);
        }
        result.body[i] = entry->second;
        ++result.sizes[entry->second];
    }
    if (!result.sizes.empty()) {
        result.largest = static_cast<std::size_t>(
            std::max_element(result.sizes.begin(), result.sizes.end()) - result.sizes.begin());
    }
    return result;
}

} // namespace mps
