#include "mps/WallNormals.hpp"

#include "core/ParticleFields.hpp"

namespace mps {

namespace {

constexpr auto fluid = static_cast<label>(ParticleType::fluid);
constexpr auto wall = static_cast<label>(ParticleType::wall);

} // namespace

void wallNormals(const NeighbourList& list, std::span<const Vector> positions, std::span<const label> types,
                 scalar l0, std::vector<Vector>& normals)
{
    const scalar re = 1.5 * l0;
    const std::size_t count = list.particleCount();
    normals.assign(count, Vector::Zero());
    for (std::size_t i = 0; i < count; ++i) {
        if (types[i] != wall) {
            continue;
        }
        Vector moment = Vector::Zero();
        scalar weight = 0;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            const scalar r = list.distances[k];
            if (types[j] == fluid || r >= re) {
                continue;
            }
            const scalar w = re / r - 1;
            moment += w * (positions[i] - positions[j]);
            weight += w;
        }
        if (weight > 0 && moment.norm() > 0.1 * l0 * weight) {
            normals[i] = moment.normalized();
        }
    }
}

} // namespace mps
