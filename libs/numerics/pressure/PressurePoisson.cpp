#include "numerics/pressure/PressurePoisson.hpp"

#include "numerics/Parallel.hpp"
#include "numerics/walls/WallTreatment.hpp"

#include <algorithm>
#include <utility>

namespace mps::numerics {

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
    const auto count = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        if (unknownOf[i] >= 0) {
            p[i] = x[unknownOf[i]];
        } else if (partnerOf[i] >= 0) {
            p[i] = x[unknownOf[partnerOf[i]]] + wallJump[i];
        } else {
            p[i] = 0;
        }
    }
}

void assemblePressureSystem(const KernelConstants& kernel, WallTreatment& walls, const PressureEquationInput& in,
                            PressureSystem& system)
{
    const NeighbourList& list = in.neighbours;
    const std::size_t count = list.particleCount();
    const Mask interacting = walls.interacting();
    auto ignored = [&](std::size_t j) { return !interacting[j]; };

    // The unknowns: the particles that solve the equation, off the free surface.
    system.unknownOf.assign(count, -1);
    system.particleOf.clear();
    for (std::size_t i = 0; i < count; ++i) {
        if (walls.solvesPressure(in.types[i]) && !in.freeSurface[i]) {
            system.unknownOf[i] = static_cast<std::int64_t>(system.particleOf.size());
            system.particleOf.push_back(static_cast<std::uint32_t>(i));
        }
    }
    const std::size_t rows = system.particleOf.size();
    // The walls that take a fluid partner's pressure plus a jump c_w; solved when the partner is.
    system.partnerOf.assign(count, -1);
    system.wallJump.assign(count, 0);
    walls.setWallPressures(in, system);
    // The column of neighbour j in a Laplacian row: its own, its partner's, or none (p = 0).
    auto columnOf = [&](std::size_t j) {
        return system.unknownOf[j] >= 0   ? system.unknownOf[j]
               : system.partnerOf[j] >= 0 ? system.unknownOf[system.partnerOf[j]]
                                          : std::int64_t{-1};
    };

    const scalar re = kernel.reLaplacian;
    const scalar laplacianFactor =
        2 * kernel.dimension / (kernel.n0Laplacian * kernel.lambdaLaplacian);
    const scalar sourceFactor =
        in.sourceRelaxation * in.rho / (kernel.n0 * in.deltaT * in.deltaT);
    const scalar compressibilityTerm = in.rho * in.compressibility / (in.deltaT * in.deltaT);

    // Pass 1: at most this many entries per row (walls sharing a partner merge in pass 2).
    std::vector<int>& rowStart = system.scratch.rowStart;
    rowStart.resize(rows + 1);
    rowStart[0] = 0;
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(rows) > parallelThreshold)
    for (std::ptrdiff_t row = 0; row < static_cast<std::ptrdiff_t>(rows); ++row) {
        const std::size_t i = system.particleOf[row];
        int entries = 1;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            entries += list.distances[k] < re && !ignored(j) && columnOf(j) >= 0;
        }
        rowStart[row + 1] = entries;
    }
    for (std::size_t row = 0; row < rows; ++row) {
        rowStart[row + 1] += rowStart[row];
    }
    // The rows go straight into the matrix's storage at their upper bounds, so that the
    // matrix is held once (a copy would cost 12 bytes an entry, a tenth of a particle's).
    SparseMatrix& A = system.matrix;
    A.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(rows));  // keeps its storage
    A.resizeNonZeros(rowStart[rows]);
    int* const columns = A.innerIndexPtr();
    scalar* const values = A.valuePtr();
    std::vector<int>& used = system.scratch.used;
    used.resize(rows);
    system.source.resize(static_cast<Eigen::Index>(rows));

    // Pass 2: each row sorted by column, entries of one column summed.
#pragma omp parallel if (static_cast<std::ptrdiff_t>(rows) > parallelThreshold)
    {
        std::vector<std::pair<int, scalar>> entries;
#pragma omp for schedule(static)
        for (std::ptrdiff_t row = 0; row < static_cast<std::ptrdiff_t>(rows); ++row) {
            const std::size_t i = system.particleOf[row];
            entries.clear();
            scalar diagonal = -compressibilityTerm;
            scalar source = sourceFactor * (kernel.n0 - in.numberDensity[i]);
            for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                const auto j = list.indices[k];
                const scalar r = list.distances[k];
                if (r >= re || ignored(j)) {
                    continue;
                }
                const scalar c = laplacianFactor * (re / r - 1);
                diagonal -= c;
                const std::int64_t column = columnOf(j);
                if (column >= 0) {
                    entries.emplace_back(static_cast<int>(column), c);
                    source -= c * system.wallJump[j];  // zero unless j is a Neumann wall
                }
            }
            if (!in.compensation.empty()) {
                source += in.compensation[i];
            }
            if (!in.compressibilityReference.empty()) {
                source -= compressibilityTerm * in.compressibilityReference[i];
            }
            if (!in.velocityDivergence.empty()) {
                source += in.rho / in.deltaT * in.velocityDivergence[i];
            }
            entries.emplace_back(static_cast<int>(row), diagonal);
            std::sort(entries.begin(), entries.end());
            int at = rowStart[row];
            for (std::size_t e = 0; e < entries.size(); ++e) {
                if (e > 0 && entries[e].first == entries[e - 1].first) {
                    values[at - 1] += entries[e].second;
                    continue;
                }
                columns[at] = entries[e].first;
                values[at] = entries[e].second;
                ++at;
            }
            used[row] = at - rowStart[row];
            system.source[row] = source;
        }
    }

    // Rows whose entries merged (Neumann walls sharing a partner) leave gaps: moved down in
    // row order, each row to at most its own start, so no row overwrites one not yet moved.
    int* const outer = A.outerIndexPtr();
    int at = 0;
    for (std::size_t row = 0; row < rows; ++row) {
        if (at != rowStart[row]) {
            std::copy_n(columns + rowStart[row], used[row], columns + at);
            std::copy_n(values + rowStart[row], used[row], values + at);
        }
        outer[row] = at;
        at += used[row];
    }
    outer[rows] = at;
    A.resizeNonZeros(at);
}

} // namespace mps::numerics
