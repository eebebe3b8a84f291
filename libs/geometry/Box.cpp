#include "geometry/Box.hpp"

namespace mps::geometry {

Box::Box(const std::string& name, const Dictionary& dict, const ShapeContext& context)
    : Shape(name, dict, context.dimension, {"min", "max"}), bounds_(readBounds(dict, context.dimension))
{
}

std::vector<LatticeSite> Box::sites(const Lattice& lattice) const
{
    const auto ranges = sitesInside(lattice, bounds_);
    std::vector<LatticeSite> sites;
    sites.reserve(ranges[0].size() * ranges[1].size() * ranges[2].size());
    for (auto k = ranges[2].first; k <= ranges[2].last; ++k) {
        for (auto j = ranges[1].first; j <= ranges[1].last; ++j) {
            for (auto i = ranges[0].first; i <= ranges[0].last; ++i) {
                sites.push_back({{i, j, k}, filledType()});
            }
        }
    }
    return sites;
}

} // namespace mps::geometry
