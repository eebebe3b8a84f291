#include "numerics/freeSurface/FreeSurface.hpp"

#include "numerics/Parallel.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace mps::numerics {

const Selector<FreeSurfaceScheme>& freeSurfaceSchemes()
{
    static const Selector<FreeSurfaceScheme> table("free-surface scheme", {
        {"numberDensity", FreeSurfaceScheme::numberDensity},
        {"coveredCircle", FreeSurfaceScheme::coveredCircle},
    });
    return table;
}

namespace {

// The circle's (or sphere's) points as bits, 64 to a word: a neighbour's arc sets a run of
// bits a few word operations at a time instead of point by point.
class CoveredPoints {
public:
    explicit CoveredPoints(int points)
        : points_(points), words_(static_cast<std::size_t>((points + 63) / 64))
    {
    }

    void clear() { std::fill(words_.begin(), words_.end(), 0); }

    void set(long point) { words_[static_cast<std::size_t>(point / 64)] |= std::uint64_t{1} << (point % 64); }

    // Sets points first..last (indices taken modulo the point count; last >= first).
    void setArc(long first, long last)
    {
        if (last - first + 1 >= points_) {
            setRange(0, points_);
            return;
        }
        const long start = ((first % points_) + points_) % points_;
        const long end = start + (last - first + 1);
        setRange(start, std::min<long>(end, points_));
        if (end > points_) {
            setRange(0, end - points_);
        }
    }

    bool all() const
    {
        for (std::size_t w = 0; w + 1 < words_.size(); ++w) {
            if (words_[w] != ~std::uint64_t{0}) {
                return false;
            }
        }
        return words_.back() == lastWordMask();
    }

private:
    // Bits [begin, end).
    void setRange(long begin, long end)
    {
        while (begin < end) {
            const long word = begin / 64;
            const long from = begin % 64;
            const long to = std::min<long>(64, from + (end - begin));
            const std::uint64_t high = to == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << to) - 1;
            words_[static_cast<std::size_t>(word)] |= high & ~((std::uint64_t{1} << from) - 1);
            begin += to - from;
        }
    }

    std::uint64_t lastWordMask() const
    {
        const int used = points_ - 64 * static_cast<int>(words_.size() - 1);
        return used == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << used) - 1;
    }

    long points_;
    std::vector<std::uint64_t> words_;
};

// True when a point of particle i's circle (sphere) is left uncovered. A neighbour at
// distance d covers the points within the angle alpha of its direction, cos(alpha) =
// (R^2 + d^2 - rc^2) / (2 R d); cover(j, d, cosAlpha) sets those points in `covered`.
template <class Cover>
bool uncovered(std::size_t i, const NeighbourList& list, Mask coverMask, scalar radius, scalar coverRadius,
               CoveredPoints& covered, Cover cover)
{
    const scalar reach = radius + coverRadius;
    covered.clear();
    for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const auto j = list.indices[k];
        const scalar d = list.distances[k];
        if (d >= reach || !coverMask[j]) {
            continue;
        }
        const scalar cosAlpha = (radius * radius + d * d - coverRadius * coverRadius) / (2 * radius * d);
        if (cosAlpha <= -1) {
            return false;  // the neighbour covers every point
        }
        if (cosAlpha >= 1) {
            continue;
        }
        cover(j, d, cosAlpha);
        if (covered.all()) {
            return false;
        }
    }
    return true;
}

// 2D: the arc |theta - phi| <= alpha around the neighbour's direction phi.
bool circleUncovered(std::size_t i, const NeighbourList& list, std::span<const Vector> positions,
                     Mask coverMask, scalar radius, scalar coverRadius, int points, CoveredPoints& covered)
{
    const scalar spacing = 2 * std::numbers::pi / points;
    return uncovered(i, list, coverMask, radius, coverRadius, covered, [&](std::uint32_t j, scalar, scalar cosAlpha) {
        const scalar alpha = std::acos(cosAlpha);
        const Vector delta = positions[j] - positions[i];
        const scalar phi = std::atan2(delta.y(), delta.x());
        const auto first = static_cast<long>(std::ceil((phi - alpha) / spacing));
        const auto last = static_cast<long>(std::floor((phi + alpha) / spacing));
        if (last >= first) {  // else an arc between two points
            covered.setArc(first, last);
        }
    });
}

// 3D: the cap u.e >= cos(alpha) around the neighbour's direction e.
bool sphereUncovered(std::size_t i, const NeighbourList& list, std::span<const Vector> positions,
                     Mask coverMask, scalar radius, scalar coverRadius, std::span<const Vector> points,
                     CoveredPoints& covered)
{
    return uncovered(i, list, coverMask, radius, coverRadius, covered, [&](std::uint32_t j, scalar d, scalar cosAlpha) {
        const Vector direction = (positions[j] - positions[i]) / d;
        for (std::size_t m = 0; m < points.size(); ++m) {
            if (points[m].dot(direction) >= cosAlpha) {
                covered.set(static_cast<long>(m));
            }
        }
    });
}

} // namespace

namespace {

// Sets undecided[i] = 1 for each candidate particle the neighbour count does not keep
// interior: fewer than settings.neighbours N0 neighbours in `counted` within the count
// radius if it is `fluid`, fewer than all N0 otherwise (most of a wall particle's
// neighbours are its own wall, so only a full count tells that its wet side is full).
// Returns their number. `undecided` may be `candidates` itself.
std::size_t markUndecided(const FreeSurfaceSettings& settings, const KernelConstants& kernel,
                          const NeighbourList& list, Mask candidates, Mask fluid, Mask counted,
                          std::span<std::uint8_t> undecided)
{
    const scalar radiusInL0 =
        settings.neighbourRadius > 0 ? settings.neighbourRadius : kernel.reNumberDensity / kernel.l0;
    const scalar radius = radiusInL0 * kernel.l0;
    if (radius > kernel.maxRadius() * (1 + 1e-12)) {
        throw Error("freeSurfaceCoeffs: neighbourRadius must not exceed the largest support radius (the neighbour "
                    "list's reach, " + std::to_string(kernel.maxRadius() / kernel.l0) + " l0)");
    }
    const int full = latticeNeighbourCount(kernel.dimension, radiusInL0);
    const scalar enough = settings.neighbours * full;
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    std::size_t remaining = 0;
#pragma omp parallel for reduction(+ : remaining) schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        bool open = false;
        if (candidates[i]) {
            int neighbours = 0;
            for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                neighbours += list.distances[k] < radius && counted[list.indices[k]];
            }
            open = neighbours < (fluid[i] ? enough : full);
        }
        undecided[i] = open;
        remaining += open;
    }
    return remaining;
}

// The scheme's own test on every candidate. With the number-density test `flags` may be
// `candidates` itself (each particle is read, then written).
std::size_t detectByScheme(const FreeSurfaceSettings& settings, const KernelConstants& kernel,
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
    const scalar coverRadius =
        settings.coverRadius > 0 ? settings.coverRadius : defaultCoverRadius(kernel.dimension);
    if ((settings.circleRadius + coverRadius) * kernel.l0 > kernel.maxRadius()) {
        throw Error("freeSurfaceCoeffs: circleRadius + coverRadius must not exceed the largest "
                    "support radius (the neighbour list's reach)");
    }
    const scalar radius = settings.circleRadius * kernel.l0;
    const scalar cover = coverRadius * kernel.l0;
    const std::vector<Vector> spherePoints =
        kernel.dimension == 3 ? coveredSpherePoints(settings.points) : std::vector<Vector>{};
#pragma omp parallel reduction(+ : surface) if (count > parallelThreshold)
    {
        CoveredPoints covered(settings.points);
#pragma omp for schedule(dynamic, 256)
        for (std::ptrdiff_t i = 0; i < count; ++i) {
            const auto particle = static_cast<std::size_t>(i);
            flags[i] = candidates[i] &&
                       (spherePoints.empty()
                            ? circleUncovered(particle, list, positions, coverMask, radius, cover, settings.points,
                                              covered)
                            : sphereUncovered(particle, list, positions, coverMask, radius, cover, spherePoints,
                                              covered));
            surface += flags[i];
        }
    }
    return surface;
}

} // namespace

scalar defaultCoverRadius(int dimension) { return dimension == 3 ? 0.9 : 0.75; }

std::vector<Vector> coveredSpherePoints(int points)
{
    // The Fibonacci lattice: equal-area bands in z, successive points a golden angle apart.
    const scalar goldenAngle = std::numbers::pi * (3 - std::sqrt(scalar(5)));
    std::vector<Vector> result;
    result.reserve(static_cast<std::size_t>(points));
    for (int k = 0; k < points; ++k) {
        const scalar z = 1 - (2 * k + 1) / scalar(points);
        const scalar r = std::sqrt(1 - z * z);
        result.emplace_back(r * std::cos(k * goldenAngle), r * std::sin(k * goldenAngle), z);
    }
    return result;
}

std::size_t detectFreeSurface(const FreeSurfaceSettings& settings, const KernelConstants& kernel,
                              const NeighbourList& list, std::span<const Vector> positions,
                              std::span<const scalar> n, Mask candidates, Mask coverMask, Mask fluid,
                              std::span<std::uint8_t> flags)
{
    if (settings.neighbours <= 0) {
        return detectByScheme(settings, kernel, list, positions, n, candidates, coverMask, flags);
    }
    // A particle the count keeps is interior whatever the test says, so the order is one of
    // cost: the number-density test is cheaper than the count, so the count runs on the
    // particles it flags; the covered circle costs more, so it runs on those the count
    // does not keep.
    if (settings.scheme == FreeSurfaceScheme::numberDensity) {
        detectByScheme(settings, kernel, list, positions, n, candidates, coverMask, flags);
        return markUndecided(settings, kernel, list, flags, fluid, coverMask, flags);
    }
    // The covered circle decides the fluid particles the count leaves; the wall particles it
    // leaves are decided by the number density. A wall particle's circle is covered by its own
    // wall wherever the wall goes on, above the water line too, so the circle cannot tell
    // that the water ends beside it; n* can. Flagged interior there, a floating box's
    // water-line row took the density deficit's negative pressure into the box's rows.
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    std::vector<std::uint8_t> undecidedFluid(list.particleCount()), undecidedWalls(list.particleCount());
    markUndecided(settings, kernel, list, candidates, fluid, coverMask, undecidedFluid);
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        undecidedWalls[i] = undecidedFluid[i] && !fluid[i];
        undecidedFluid[i] = undecidedFluid[i] && fluid[i];
    }
    FreeSurfaceSettings byDensity = settings;
    byDensity.scheme = FreeSurfaceScheme::numberDensity;
    std::size_t surface =
        detectByScheme(byDensity, kernel, list, positions, n, undecidedWalls, coverMask, undecidedWalls);
    surface += detectByScheme(settings, kernel, list, positions, n, undecidedFluid, coverMask, flags);
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        flags[i] = flags[i] || undecidedWalls[i];
    }
    return surface;
}

} // namespace mps::numerics
