#include "geometry/Tank.hpp"

#include "core/Selector.hpp"

#include <algorithm>

namespace mps::geometry {

namespace {

// The sides `sides` may list, as 2 axis + end (0 the lower end, 1 the upper).
const Selector<int>& sidesOf(int dimension)
{
    static const Selector<int> square("side of a 2D tank", {
        {"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3},
    });
    static const Selector<int> cube("side of a 3D tank", {
        {"left", 0}, {"right", 1}, {"bottom", 2}, {"top", 3}, {"back", 4}, {"front", 5},
    });
    return dimension == 3 ? cube : square;
}

// top open | closed, without `sides`.
const Selector<bool>& topClosed()
{
    static const Selector<bool> table("tank top", {{"open", false}, {"closed", true}});
    return table;
}

} // namespace

Tank::Tank(const std::string& name, const Dictionary& dict, const ShapeContext& context)
    : Shape(name, dict, context.dimension, {"min", "max", "layers", "top", "sides"}),
      dimension_(context.dimension),
      inner_(readBounds(dict, context.dimension)),
      layers_(dict.get<int>("layers"))
{
    if (role() != Role::wall) {
        throw dict.error("role", "a tank is made of wall particles: its role must be wall "
                                 "(fill it with a box of role fluid)");
    }
    if (layers_ < 1) {
        throw dict.error("layers", "expected at least 1 wall layer, found " + std::to_string(layers_));
    }

    if (!dict.found("sides")) {
        for (int axis = 0; axis < dimension_; ++axis) {
            walled_[axis] = {true, true};
        }
        walled_[1][1] = topClosed().select(dict, "top", "open");
        return;
    }
    if (dict.found("top")) {
        throw dict.error("top", "give either 'top' or 'sides', not both: 'sides' lists every walled side");
    }
    for (const int side : sidesOf(dimension_).selectEach(dict, "sides")) {
        walled_[side / 2][side % 2] = true;
    }
    if (std::none_of(walled_.begin(), walled_.end(), [](const auto& ends) { return ends[0] || ends[1]; })) {
        throw dict.error("sides", "a tank needs at least one walled side");
    }
}

std::vector<LatticeSite> Tank::sites(const Lattice& lattice) const
{
    const auto inner = sitesInside(lattice, inner_);
    auto outer = inner;
    for (int axis = 0; axis < dimension_; ++axis) {
        if (inner[axis].empty()) {
            throw Error("tank '" + name() + "': its inner space holds no lattice site along " +
                            "xyz"[axis] + " (it is narrower than l0 = " + std::to_string(lattice.l0()) +
                            " there)",
                        where());
        }
        outer[axis].first -= walled_[axis][0] ? layers_ : 0;
        outer[axis].last += walled_[axis][1] ? layers_ : 0;
    }

    // A site's layer is how many cells it lies outside the inner space, the largest over
    // the axes, so corner sites belong to the layer they continue.
    const auto layerOf = [&](const LatticeIndex& index) {
        std::int32_t layer = 0;
        for (int axis = 0; axis < dimension_; ++axis) {
            layer = std::max({layer, inner[axis].first - index[axis], index[axis] - inner[axis].last});
        }
        return layer;
    };

    std::vector<LatticeSite> sites;
    for (auto k = outer[2].first; k <= outer[2].last; ++k) {
        for (auto j = outer[1].first; j <= outer[1].last; ++j) {
            for (auto i = outer[0].first; i <= outer[0].last; ++i) {
                const LatticeIndex index{i, j, k};
                if (const auto layer = layerOf(index); layer > 0) {
                    sites.push_back({index, layer == 1 ? ParticleType::wall : ParticleType::dummy});
                }
            }
        }
    }
    return sites;
}

} // namespace mps::geometry
