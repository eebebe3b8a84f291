#include "post/LatticeInfo.hpp"

#include "core/Error.hpp"

namespace mps {

LatticeInfo LatticeInfo::read(const Case& simulationCase)
{
    return fromDictionary(simulationCase.readConstant("lattice"));
}

LatticeInfo LatticeInfo::fromDictionary(const Dictionary& dict)
{
    LatticeInfo info;
    info.dimension = dict.get<int>("dimension");
    if (info.dimension != 2 && info.dimension != 3) {
        throw dict.error("dimension", "expected 2 or 3, not " + std::to_string(info.dimension));
    }
    info.l0 = dict.get<scalar>("l0");
    if (!(info.l0 > 0)) {
        throw dict.error("l0", "expected a positive spacing");
    }
    info.boundsMin = dict.get<Vector>("boundsMin");
    info.boundsMax = dict.get<Vector>("boundsMax");
    return info;
}

bool LatticeInfo::contains(const Vector& point, scalar tolerance) const
{
    for (int d = 0; d < dimension; ++d) {
        if (point[d] < boundsMin[d] - tolerance || point[d] > boundsMax[d] + tolerance) {
            return false;
        }
    }
    return true;
}

} // namespace mps
