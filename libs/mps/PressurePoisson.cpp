#include "mps/PressurePoisson.hpp"

#include "mps/Parallel.hpp"

#include "core/ParticleFields.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace mps {

namespace {

constexpr auto fluid = static_cast<label>(ParticleType::fluid);
constexpr auto wall = static_cast<label>(ParticleType::wall);
constexpr auto dummy = static_cast<label>(ParticleType::dummy);

// The nearest fluid neighbour of particle i, or -1.
std::int64_t nearestFluid(const NeighbourList& list, std::span<const label> types, std::size_t i)
{
    std::int64_t nearest = -1;
    scalar best = std::numeric_limits<scalar>::max();
    for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        if (types[list.indices[k]] == fluid && list.distances[k] < best) {
            best = list.distances[k];
            nearest = list.indices[k];
        }
    }
    return nearest;
}

} // namespace

DenseVector PressureSystem::gather(std::span<const scalar> p) const
{
    DenseVector x(static_cast<Eigen::Index>(size()));
    for (std::size_t row = 0; row < size(); ++row) {
        x[static_cast<Eigen::Index>(row)] = p[particleOf[row]];
    }
    return x;
}

void PressureSystem::scatter(const DenseVector& x, std::span<scalar> p) const
{
    for (std::size_t i = 0; i < p.size(); ++i) {
        p[i] = unknownOf[i] < 0 ? 0 : x[unknownOf[i]];
    }
}

void assemblePressureSystem(const KernelConstants& kernel, WallBoundary wallBoundary,
                            const PressureEquationInput& in, PressureSystem& system)
{
    const NeighbourList& list = in.neighbours;
    const std::size_t count = list.particleCount();
    const bool neumann = hasNeumannRows(wallBoundary);
    // Dummies are walls with Neumann layers; otherwise they take no part in the equation.
    const bool dummiesAreWalls = wallBoundary == WallBoundary::neumannLayers;
    auto isWall = [&](label t) { return t == wall || (dummiesAreWalls && t == dummy); };
    auto ignored = [&](label t) { return t == dummy && !dummiesAreWalls; };

    // Which particles carry an unknown pressure, and (Neumann) each wall's fluid partner.
    system.unknownOf.assign(count, -1);
    system.particleOf.clear();
    std::vector<std::int64_t> partner(count, -1);
    for (std::size_t i = 0; i < count; ++i) {
        const label type = in.types[i];
        bool solved = false;
        if (type == fluid) {
            solved = !in.freeSurface[i];
        } else if (isWall(type)) {
            if (neumann) {
                partner[i] = nearestFluid(list, in.types, i);
                solved = partner[i] >= 0 && !in.freeSurface[partner[i]];
            } else {
                solved = !in.freeSurface[i];
            }
        }
        if (solved) {
            system.unknownOf[i] = static_cast<std::int64_t>(system.particleOf.size());
            system.particleOf.push_back(static_cast<std::uint32_t>(i));
        }
    }

    const std::size_t rows = system.particleOf.size();
    const scalar re = kernel.reLaplacian;
    const scalar laplacianFactor =
        2 * kernel.dimension / (kernel.n0Laplacian * kernel.lambdaLaplacian);
    const scalar wallRowScale = 2 * kernel.dimension / kernel.lambdaLaplacian;
    const scalar sourceFactor =
        in.sourceRelaxation * in.rho / (kernel.n0 * in.deltaT * in.deltaT);
    const scalar compressibilityTerm = in.rho * in.compressibility / (in.deltaT * in.deltaT);
    auto isNeumannRow = [&](std::size_t i) { return neumann && isWall(in.types[i]); };

    // Pass 1: entries per row, so that rows can be filled in parallel.
    std::vector<int> rowStart(rows + 1, 0);
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(rows) > parallelThreshold)
    for (std::ptrdiff_t row = 0; row < static_cast<std::ptrdiff_t>(rows); ++row) {
        const std::size_t i = system.particleOf[row];
        int entries = 1;
        if (isNeumannRow(i)) {
            entries += system.unknownOf[partner[i]] >= 0;
        } else {
            for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                const auto j = list.indices[k];
                entries += list.distances[k] < re && !ignored(in.types[j]) &&
                           system.unknownOf[j] >= 0;
            }
        }
        rowStart[row + 1] = entries;
    }
    for (std::size_t row = 0; row < rows; ++row) {
        rowStart[row + 1] += rowStart[row];
    }

    SparseMatrix& A = system.matrix;
    A = SparseMatrix(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));
    A.resizeNonZeros(rowStart[rows]);
    std::copy(rowStart.begin(), rowStart.end(), A.outerIndexPtr());
    int* columns = A.innerIndexPtr();
    scalar* values = A.valuePtr();
    system.source.resize(static_cast<Eigen::Index>(rows));

    // Pass 2: the entries, each row sorted by column as compressed storage expects.
#pragma omp parallel if (static_cast<std::ptrdiff_t>(rows) > parallelThreshold)
    {
        std::vector<std::pair<int, scalar>> entries;
#pragma omp for schedule(static)
        for (std::ptrdiff_t row = 0; row < static_cast<std::ptrdiff_t>(rows); ++row) {
            const std::size_t i = system.particleOf[row];
            entries.clear();
            scalar diagonal = 0;
            scalar source = 0;
            if (isNeumannRow(i)) {
                const auto f = static_cast<std::size_t>(partner[i]);
                diagonal = wallRowScale;
                source = in.velocities.empty()
                             ? wallRowScale * in.rho * in.wallForce.dot(in.positions[i] - in.positions[f])
                             : wallRowScale * in.rho / in.deltaT *
                                   (in.velocities[f] - in.velocities[i]).dot(in.positions[i] - in.positions[f]);
                if (system.unknownOf[f] >= 0) {
                    entries.emplace_back(static_cast<int>(system.unknownOf[f]), -wallRowScale);
                }
            } else {
                for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                    const auto j = list.indices[k];
                    const scalar r = list.distances[k];
                    if (r >= re || ignored(in.types[j])) {
                        continue;
                    }
                    const scalar c = laplacianFactor * (re / r - 1);
                    diagonal -= c;
                    if (system.unknownOf[j] >= 0) {
                        entries.emplace_back(static_cast<int>(system.unknownOf[j]), c);
                    }
                }
                diagonal -= compressibilityTerm;
                source = sourceFactor * (kernel.n0 - in.numberDensity[i]);
                if (!in.compensation.empty()) {
                    source += in.compensation[i];
                }
                if (!in.velocityDivergence.empty()) {
                    source += in.rho / in.deltaT * in.velocityDivergence[i];
                }
            }
            entries.emplace_back(static_cast<int>(row), diagonal);
            std::sort(entries.begin(), entries.end());
            int at = rowStart[row];
            for (const auto& [column, value] : entries) {
                columns[at] = column;
                values[at] = value;
                ++at;
            }
            system.source[row] = source;
        }
    }
}

} // namespace mps
