#include "geometry/Bounds.hpp"

#include "geometry/PointInput.hpp"

#include <sstream>

namespace mps {

Bounds readBounds(const Dictionary& dict, int dimension)
{
    const Bounds bounds{readPoint(dict, "min", dimension), readPoint(dict, "max", dimension)};
    for (int axis = 0; axis < dimension; ++axis) {
        if (!(bounds.max[axis] > bounds.min[axis])) {
            std::ostringstream message;
            message << "max must be greater than min along every axis, but along "
                    << "xyz"[axis] << " max is " << bounds.max[axis] << " and min is "
                    << bounds.min[axis];
            throw dict.error("max", message.str());
        }
    }
    return bounds;
}

std::array<IndexRange, 3> sitesInside(const Lattice& lattice, const Bounds& bounds)
{
    std::array<IndexRange, 3> ranges;
    for (int axis = 0; axis < 3; ++axis) {
        ranges[axis] = lattice.inside(axis, bounds.min[axis], bounds.max[axis]);
    }
    return ranges;
}

} // namespace mps
