#include "numerics/walls/WallNormals.hpp"

#include "core/ParticleFields.hpp"
#include "numerics/Parallel.hpp"

#include <limits>

namespace mps::numerics {

namespace {

constexpr auto wall = static_cast<label>(ParticleType::wall);
constexpr auto dummy = static_cast<label>(ParticleType::dummy);

} // namespace

void wallNormals(const NeighbourList& list, std::span<const Vector> positions, std::span<const label> types,
                 scalar l0, std::vector<Vector>& normals)
{
    const scalar ring = 1.5 * l0;       // the nearest ring, diagonals included
    const scalar alongWall = 1.1 * l0;  // the neighbours on the wall's own line
    const std::size_t count = list.particleCount();
    normals.assign(count, Vector::Zero());
    const auto parallel = static_cast<std::ptrdiff_t>(count) > parallelThreshold;
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < count; ++i) {
        if (types[i] != wall) {
            continue;
        }
        Vector moment = Vector::Zero();
        Vector bend = Vector::Zero();
        scalar weight = 0;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            const scalar r = list.distances[k];
            if (types[j] == dummy && r < ring) {
                const scalar w = ring / r - 1;
                moment += w * (positions[i] - positions[j]);
                weight += w;
            } else if (types[j] == wall && r < alongWall) {
                bend += positions[j] - positions[i];
            }
        }
        if (bend.norm() < 0.5 * l0 && weight > 0 && moment.norm() > 0.1 * l0 * weight) {
            normals[i] = moment.normalized();
        }
    }
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < count; ++i) {
        if (types[i] != dummy) {
            continue;
        }
        scalar nearest = std::numeric_limits<scalar>::max();
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            if (types[j] == wall && list.distances[k] < nearest) {
                nearest = list.distances[k];
                normals[i] = normals[j];
            }
        }
    }
}

} // namespace mps::numerics
