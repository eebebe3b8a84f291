#include "mps/FreeSurface.hpp"

#include "mps/Parallel.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace mps {

namespace {

bool circleUncovered(std::size_t i, const NeighbourList& list, std::span<const Vector> positions,
                     Mask coverMask, scalar radius, scalar cover, int points,
                     std::vector<std::uint8_t>& covered)
{
    const scalar reach = radius + cover;
    const scalar spacing = 2 * std::numbers::pi / points;
    std::fill(covered.begin(), covered.end(), 0);
    int coveredCount = 0;
    for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const auto j = list.indices[k];
        const scalar d = list.distances[k];
        if (d >= reach || !coverMask[j]) {
            continue;
        }
        const scalar cosAlpha = (radius * radius + d * d - cover * cover) / (2 * radius * d);
        if (cosAlpha <= -1) {
            return false;  // the neighbour covers the whole circle
        }
        if (cosAlpha >= 1) {
            continue;
        }
        const scalar alpha = std::acos(cosAlpha);
        const Vector delta = positions[j] - positions[i];
        const scalar phi = std::atan2(delta.y(), delta.x());
        const auto first = static_cast<long>(std::ceil((phi - alpha) / spacing));
        const auto last = static_cast<long>(std::floor((phi + alpha) / spacing));
        for (long m = first; m <= last; ++m) {
            const long index = ((m % points) + points) % points;
            if (!covered[index]) {
                covered[index] = 1;
                if (++coveredCount == points) {
                    return false;
                }
            }
        }
    }
    return true;
}

} // namespace

std::size_t detectFreeSurface(const FreeSurfaceSettings& settings, const KernelConstants& kernel,
                              const NeighbourList& list, std::span<const Vector> positions,
                              std::span<const scalar> n, Mask candidates, Mask coverMask,
                              std::span<std::uint8_t> flags)
{
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    std::size_t surface = 0;
    if (settings.scheme == FreeSurfaceScheme::numberDensity) {
        const scalar threshold = settings.beta * kernel.n0;
#pragma omp parallel for reduction(+ : surface) schedule(static) if (count > parallelThreshold)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            flags[i] = candidates[i] && n[i] < threshold;
            surface += flags[i];
        }
        return surface;
    }
    if (kernel.dimension != 2) {
        throw Error("the coveredCircle free-surface test is two-dimensional; use "
                    "'freeSurface numberDensity;' in system/mpsSchemes for a 3D case");
    }
    if ((settings.circleRadius + settings.coverRadius) * kernel.l0 > kernel.maxRadius()) {
        throw Error("freeSurfaceCoeffs: circleRadius + coverRadius must not exceed the largest "
                    "support radius (the neighbour list's reach)");
    }
    const scalar radius = settings.circleRadius * kernel.l0;
    const scalar cover = settings.coverRadius * kernel.l0;
#pragma omp parallel reduction(+ : surface) if (count > parallelThreshold)
    {
        std::vector<std::uint8_t> covered(static_cast<std::size_t>(settings.points));
#pragma omp for schedule(dynamic, 256)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            flags[i] = candidates[i] && circleUncovered(static_cast<std::size_t>(i), list, positions,
                                                        coverMask, radius, cover,
                                                        settings.points, covered);
            surface += flags[i];
        }
    }
    return surface;
}

} // namespace mps
