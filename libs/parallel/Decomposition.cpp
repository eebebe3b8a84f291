#include "parallel/Decomposition.hpp"

#include "core/Selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace mps::parallel {

namespace {

constexpr scalar infinity = std::numeric_limits<scalar>::infinity();

const Selector<DecompositionMethod>& methods()
{
    static const Selector<DecompositionMethod> table("decomposition method", {
        {"simple", DecompositionMethod::simple},
        {"recursiveBisection", DecompositionMethod::recursiveBisection},
    });
    return table;
}

// The box around everything: faces at infinity.
Bounds everywhere()
{
    return Bounds{Vector::Constant(-infinity), Vector::Constant(infinity)};
}

// Cuts `box`, holding the points `indices`, into `parts` boxes appended to `boxes`.
void bisect(std::span<const Vector> points, std::span<std::size_t> indices, const Bounds& box, int parts,
            int dimension, std::vector<Bounds>& boxes)
{
    if (parts == 1) {
        boxes.push_back(box);
        return;
    }
    // Across the points' longest extent (not the box's, whose outer faces are infinite).
    int axis = 0;
    scalar longest = -1;
    for (int k = 0; k < dimension; ++k) {
        scalar low = infinity;
        scalar high = -infinity;
        for (const std::size_t i : indices) {
            low = std::min(low, points[i][k]);
            high = std::max(high, points[i][k]);
        }
        if (high - low > longest) {
            longest = high - low;
            axis = k;
        }
    }
    const int lowerParts = parts / 2;
    const std::size_t lowerCount = indices.size() * static_cast<std::size_t>(lowerParts) / static_cast<std::size_t>(parts);
    Bounds lower = box;
    Bounds upper = box;
    scalar cut = 0;
    if (indices.empty()) {
        cut = std::isfinite(box.min[axis]) && std::isfinite(box.max[axis]) ? 0.5 * (box.min[axis] + box.max[axis]) : 0;
    } else {
        auto byAxis = [&](std::size_t a, std::size_t b) { return points[a][axis] < points[b][axis]; };
        std::nth_element(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(lowerCount), indices.end(), byAxis);
        const scalar above = points[indices[lowerCount]][axis];
        // Half-way to the largest point below, so that lattice rows fall to one side.
        scalar below = above;
        if (lowerCount > 0) {
            below = points[*std::max_element(indices.begin(), indices.begin() + static_cast<std::ptrdiff_t>(lowerCount), byAxis)][axis];
        }
        cut = 0.5 * (below + above);
    }
    lower.max[axis] = cut;
    upper.min[axis] = cut;
    // The points on the cut belong to the upper box (boxes hold their lower faces).
    const auto split = std::partition(indices.begin(), indices.end(), [&](std::size_t i) { return points[i][axis] < cut; });
    const auto lowerSize = static_cast<std::size_t>(split - indices.begin());
    bisect(points, indices.subspan(0, lowerSize), lower, lowerParts, dimension, boxes);
    bisect(points, indices.subspan(lowerSize), upper, parts - lowerParts, dimension, boxes);
}

} // namespace

DecomposeSettings DecomposeSettings::read(const Dictionary& dict, int dimension)
{
    dict.checkKeywords({"numberOfSubdomains", "method", "simpleCoeffs", "rebalance"});
    DecomposeSettings s;
    s.subdomains = dict.get<int>("numberOfSubdomains");
    if (s.subdomains < 1) {
        throw dict.error("numberOfSubdomains", "numberOfSubdomains must be at least 1");
    }
    s.method = methods().select(dict, "method");
    if (s.method == DecompositionMethod::simple) {
        const Dictionary& coeffs = dict.subDict("simpleCoeffs");
        coeffs.checkKeywords({"n"});
        const Vector n = coeffs.get<Vector>("n");
        for (int k = 0; k < 3; ++k) {
            s.n[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(n[k]));
            if (s.n[static_cast<std::size_t>(k)] < 1 || n[k] != std::round(n[k])) {
                throw coeffs.error("n", "n must be three whole numbers of at least 1 (boxes along x, y and z)");
            }
        }
        if (dimension == 2 && s.n[2] != 1) {
            throw coeffs.error("n", "a 2D case has one box along z: n (nx ny 1)");
        }
        if (s.n[0] * s.n[1] * s.n[2] != s.subdomains) {
            throw coeffs.error("n", "n (" + std::to_string(s.n[0]) + " " + std::to_string(s.n[1]) + " " +
                                        std::to_string(s.n[2]) + ") makes " +
                                        std::to_string(s.n[0] * s.n[1] * s.n[2]) +
                                        " boxes, but numberOfSubdomains is " + std::to_string(s.subdomains));
        }
    }
    if (const Dictionary* rebalance = dict.findDict("rebalance")) {
        rebalance->checkKeywords({"interval", "maxImbalance"});
        s.rebalanceInterval = rebalance->get<int>("interval");
        if (s.rebalanceInterval < 1) {
            throw rebalance->error("interval", "interval must be at least 1 (steps)");
        }
        s.maxImbalance = rebalance->getOrDefault<scalar>("maxImbalance", s.maxImbalance);
        if (!(s.maxImbalance >= 0)) {
            throw rebalance->error("maxImbalance", "maxImbalance must not be negative (a fraction of the mean count)");
        }
        if (s.method != DecompositionMethod::recursiveBisection) {
            throw rebalance->error("interval", "rebalancing cuts by particle count: it needs method recursiveBisection");
        }
    }
    return s;
}

DecomposeSettings DecomposeSettings::read(const Case& simulationCase, int dimension)
{
    return read(simulationCase.readSystem("decomposeParDict"), dimension);
}

Decomposition Decomposition::simple(const Bounds& domain, const std::array<int, 3>& n)
{
    std::vector<Bounds> boxes;
    const Vector size = domain.max - domain.min;
    for (int k = 0; k < n[2]; ++k) {
        for (int j = 0; j < n[1]; ++j) {
            for (int i = 0; i < n[0]; ++i) {
                const std::array<int, 3> at{i, j, k};
                Bounds box = everywhere();
                for (std::size_t axis = 0; axis < 3; ++axis) {
                    const auto a = static_cast<Eigen::Index>(axis);
                    if (at[axis] > 0) {
                        box.min[a] = domain.min[a] + size[a] * at[axis] / n[axis];
                    }
                    if (at[axis] + 1 < n[axis]) {
                        box.max[a] = domain.min[a] + size[a] * (at[axis] + 1) / n[axis];
                    }
                }
                boxes.push_back(box);
            }
        }
    }
    return Decomposition(std::move(boxes));
}

Decomposition Decomposition::recursiveBisection(std::span<const Vector> points, int parts, int dimension)
{
    std::vector<std::size_t> indices(points.size());
    std::iota(indices.begin(), indices.end(), std::size_t{0});
    std::vector<Bounds> boxes;
    bisect(points, indices, everywhere(), parts, dimension, boxes);
    return Decomposition(std::move(boxes));
}

Decomposition Decomposition::make(const DecomposeSettings& settings, const Bounds& domain,
                                  std::span<const Vector> points, int dimension)
{
    return settings.method == DecompositionMethod::simple
               ? simple(domain, settings.n)
               : recursiveBisection(points, settings.subdomains, dimension);
}

int Decomposition::owner(const Vector& x) const
{
    for (std::size_t r = 0; r < boxes_.size(); ++r) {
        const Bounds& box = boxes_[r];
        if ((x.array() >= box.min.array()).all() && (x.array() < box.max.array()).all()) {
            return static_cast<int>(r);
        }
    }
    throw Error("no subdomain holds the point (" + std::to_string(x[0]) + " " + std::to_string(x[1]) + " " +
                std::to_string(x[2]) + "): a position is not finite");
}

bool Decomposition::near(int part, const Vector& x, scalar distance) const
{
    const Bounds& box = boxes_[static_cast<std::size_t>(part)];
    const Vector outside = (box.min - x).cwiseMax(x - box.max).cwiseMax(0);
    return outside.squaredNorm() < distance * distance;
}

scalar imbalance(std::span<const std::int64_t> counts)
{
    if (counts.empty()) {
        return 0;
    }
    const auto total = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
    if (total == 0) {
        return 0;
    }
    const scalar mean = static_cast<scalar>(total) / static_cast<scalar>(counts.size());
    return static_cast<scalar>(*std::max_element(counts.begin(), counts.end())) / mean - 1;
}

} // namespace mps::parallel
