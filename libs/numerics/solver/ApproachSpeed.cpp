#include "numerics/solver/ApproachSpeed.hpp"

#include "numerics/Parallel.hpp"

#include <algorithm>

namespace mps::numerics {

scalar maxApproachSpeed(const NeighbourList& list, std::span<const Vector> positions,
                        std::span<const Vector> velocities, std::span<const std::uint8_t> fluidMask, scalar radius)
{
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    scalar fastest = 0;
#pragma omp parallel reduction(max : fastest) if (count > parallelThreshold)
    {
        const auto [begin, end] = balancedRange(count, fluidMask);
        for (std::ptrdiff_t i = begin; i < end; ++i) {
            if (!fluidMask[i]) {
                continue;
            }
            for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                const auto j = list.indices[k];
                // The list may be a step old: the distance is that of now.
                const Vector separation = positions[j] - positions[i];
                const scalar r = separation.norm();
                if (r < radius && r > 0) {
                    fastest = std::max(fastest, -(velocities[j] - velocities[i]).dot(separation) / r);
                }
            }
        }
    }
    return fastest;
}

} // namespace mps::numerics
