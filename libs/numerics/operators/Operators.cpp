#include "numerics/operators/Operators.hpp"

#include "numerics/Parallel.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace mps::numerics {

const Selector<GradientScheme>& gradientSchemes()
{
    static const Selector<GradientScheme> table("gradient scheme", {
        {"standard", GradientScheme::standard},
        {"minimumPressure", GradientScheme::minimumPressure},
        {"hydrostaticMinimumPressure", GradientScheme::hydrostaticMinimumPressure},
    });
    return table;
}

void numberDensity(const NeighbourList& list, scalar re, Mask neighbourMask, std::span<scalar> n)
{
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        scalar sum = 0;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const scalar r = list.distances[k];
            if (r < re && neighbourMask[list.indices[k]]) {
                sum += re / r - 1;
            }
        }
        n[i] = sum;
    }
}

namespace {

template <int Dim> using Matrix = Eigen::Matrix<scalar, Dim, Dim>;
template <int Dim> using Offset = Eigen::Matrix<scalar, Dim, 1>;

// Khayyer & Gotoh's corrective matrix: the inverse of sum_j w r_ij r_ij^T / r_ij^2, which
// makes the gradient exact for linear fields in any neighbourhood. False when the
// neighbourhood is too thin to invert (a lone splash particle, a single row): the
// uncorrected operator is used there.
template <int Dim> bool invertMoment(const Matrix<Dim>& moment, Matrix<Dim>& inverse)
{
    if (!(moment.determinant() > 1e-3 * std::pow(moment.trace(), Dim))) {
        return false;
    }
    inverse = moment.inverse();
    return true;
}

// Calls visit(j, w / r_ij^2, r_j - r_i) for the neighbours j of i within re that `mask`
// admits, and accumulates the corrective moment sum_j w/r^2 r_ij r_ij^T when asked to.
// Dim components only: in 2D the third is zero, and 2 x 2 moments are half the work.
template <int Dim, class Visit>
void visitGradientPairs(const NeighbourList& list, std::size_t i, scalar re, Mask mask,
                        std::span<const Vector> positions, bool withMoment, Matrix<Dim>& moment,
                        Visit&& visit)
{
    moment.setZero();
    for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
        const auto j = list.indices[k];
        const scalar r = list.distances[k];
        if (r < re && mask[j]) {
            const scalar weight = (re / r - 1) / (r * r);
            const Offset<Dim> rij = (positions[j] - positions[i]).template head<Dim>();
            visit(j, weight, rij);
            if (withMoment) {
                moment.noalias() += weight * rij * rij.transpose();
            }
        }
    }
}

template <int Dim>
void gradientIn(const NeighbourList& list, const KernelConstants& kernel, const GradientForm& form,
                std::span<const Vector> positions, std::span<const scalar> phi, Mask neighbourMask,
                Mask minimumMask, Mask targetMask, std::span<Vector> result)
{
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    const scalar re = kernel.reGradient;
    const scalar factor = kernel.dimension / kernel.n0Gradient;
#pragma omp parallel if (count > parallelThreshold)
    {
        const auto [begin, end] = balancedRange(count, targetMask);
        for (std::ptrdiff_t i = begin; i < end; ++i) {
            result[i].setZero();
            if (!targetMask[i]) {
                continue;
            }
            // The reference min(phi_i, min_j (phi_j + s r_ij)): with s = 0 the neighbourhood's
            // minimum; with the hydrostatic slope s no neighbour of a field at rest is low enough
            // to count, and the gradient is the standard one.
            scalar reference = phi[i];
            if (form.scheme != GradientScheme::standard) {
                const scalar slope =
                    form.scheme == GradientScheme::hydrostaticMinimumPressure ? form.hydrostaticSlope : 0;
                for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
                    const auto j = list.indices[k];
                    if (list.distances[k] < re && minimumMask[j]) {
                        reference = std::min(reference, phi[j] + slope * list.distances[k]);
                    }
                }
            }
            Offset<Dim> sum = Offset<Dim>::Zero();
            Matrix<Dim> moment;
            visitGradientPairs<Dim>(list, static_cast<std::size_t>(i), re, neighbourMask, positions,
                                    form.correctiveMatrix, moment,
                                    [&](std::uint32_t j, scalar weight, const Offset<Dim>& rij) {
                                        sum += ((phi[j] - reference) * weight) * rij;
                                    });
            Matrix<Dim> inverse;
            result[i].template head<Dim>() =
                form.correctiveMatrix && invertMoment<Dim>(moment, inverse) ? Offset<Dim>(inverse * sum)
                                                                             : Offset<Dim>(factor * sum);
        }
    }
}

template <int Dim>
void divergenceIn(const NeighbourList& list, const KernelConstants& kernel, bool correctiveMatrix,
                  std::span<const Vector> positions, std::span<const Vector> u, Mask neighbourMask,
                  Mask targetMask, std::span<scalar> result)
{
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    const scalar re = kernel.reGradient;
    const scalar factor = kernel.dimension / kernel.n0Gradient;
#pragma omp parallel if (count > parallelThreshold)
    {
        const auto [begin, end] = balancedRange(count, targetMask);
        for (std::ptrdiff_t i = begin; i < end; ++i) {
            if (!targetMask[i]) {
                result[i] = 0;
                continue;
            }
            // sum_j w/r^2 (u_j - u_i)(r_j - r_i)^T: its trace is the plain divergence sum.
            Matrix<Dim> velocityMoment = Matrix<Dim>::Zero();
            Matrix<Dim> moment;
            const Offset<Dim> ui = u[i].template head<Dim>();
            visitGradientPairs<Dim>(list, static_cast<std::size_t>(i), re, neighbourMask, positions, correctiveMatrix,
                                    moment, [&](std::uint32_t j, scalar weight, const Offset<Dim>& rij) {
                                        velocityMoment.noalias() +=
                                            (weight * (u[j].template head<Dim>() - ui)) * rij.transpose();
                                    });
            Matrix<Dim> inverse;
            result[i] = correctiveMatrix && invertMoment<Dim>(moment, inverse) ? (velocityMoment * inverse).trace()
                                                                                 : factor * velocityMoment.trace();
        }
    }
}

} // namespace

void gradient(const NeighbourList& list, const KernelConstants& kernel, const GradientForm& form,
              std::span<const Vector> positions, std::span<const scalar> phi, Mask neighbourMask,
              Mask minimumMask, Mask targetMask, std::span<Vector> result)
{
    if (kernel.dimension == 2) {
        gradientIn<2>(list, kernel, form, positions, phi, neighbourMask, minimumMask, targetMask, result);
    } else {
        gradientIn<3>(list, kernel, form, positions, phi, neighbourMask, minimumMask, targetMask, result);
    }
}

void divergence(const NeighbourList& list, const KernelConstants& kernel, bool correctiveMatrix,
                std::span<const Vector> positions, std::span<const Vector> u, Mask neighbourMask,
                Mask targetMask, std::span<scalar> result)
{
    if (kernel.dimension == 2) {
        divergenceIn<2>(list, kernel, correctiveMatrix, positions, u, neighbourMask, targetMask, result);
    } else {
        divergenceIn<3>(list, kernel, correctiveMatrix, positions, u, neighbourMask, targetMask, result);
    }
}

namespace {

template <class T>
void laplacianOf(const NeighbourList& list, const KernelConstants& kernel, std::span<const T> phi,
                 Mask neighbourMask, Mask targetMask, std::span<T> result, const T& zero)
{
    const auto count = static_cast<std::ptrdiff_t>(list.particleCount());
    const scalar re = kernel.reLaplacian;
    const scalar factor = 2 * kernel.dimension / (kernel.n0Laplacian * kernel.lambdaLaplacian);
#pragma omp parallel for schedule(static) if (count > parallelThreshold)
    for (std::ptrdiff_t i = 0; i < count; ++i) {
        if (!targetMask[i]) {
            result[i] = zero;
            continue;
        }
        T sum = zero;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            const scalar r = list.distances[k];
            if (r < re && neighbourMask[j]) {
                sum += (re / r - 1) * (phi[j] - phi[i]);
            }
        }
        result[i] = factor * sum;
    }
}

} // namespace

void laplacian(const NeighbourList& list, const KernelConstants& kernel,
               std::span<const scalar> phi, Mask neighbourMask, Mask targetMask,
               std::span<scalar> result)
{
    laplacianOf<scalar>(list, kernel, phi, neighbourMask, targetMask, result, 0.0);
}

void laplacian(const NeighbourList& list, const KernelConstants& kernel,
               std::span<const Vector> phi, Mask neighbourMask, Mask targetMask,
               std::span<Vector> result)
{
    laplacianOf<Vector>(list, kernel, phi, neighbourMask, targetMask, result, Vector::Zero());
}

} // namespace mps::numerics
