#pragma once
// Description
//     Values of particle fields at fixed points, from the fluid particles around each
//     point. Every method is a weighted sum over particles j within `radius` of the point
//     x, with the MPS weight w(r) = re/r - 1 (re = radius), so the weights are computed
//     once per particle state (locate()) and applied to as many fields as wanted:
//
//       weightedAverage   phi(x) = sum_fluid w_j phi_j / sum_fluid w_j (a Shepard
//                         average): exact for a uniform field, and the fluid value next to
//                         a wall or the free surface is not diluted by the missing side.
//       kernelNormalised  phi(x) = sum_fluid w_j phi_j / max(n0, n(x)), n0 the lattice
//                         number density for this radius and n(x) the number density of
//                         all particles (fluid, wall, dummy) at x. Like the MPS operators
//                         it fades where the neighbourhood is not full (towards the free
//                         surface); the max keeps it bounded by the neighbours' values at a
//                         point close to a particle, where n(x) exceeds n0.
//       wallSensor        for a sensor on a wall (the common practice of MPS papers: the
//                         pressure of the fluid next to the sensor): the weighted average
//                         over the first fluid layer facing the point, i.e. the fluid
//                         particles within (d_min + l0/2) of it, d_min the distance of the
//                         nearest fluid particle. Wall and dummy particles never contribute.
//
//     A particle closer to the point than l0/100 is weighted as if it were at l0/100, so
//     a particle sitting on the point dominates without an infinite weight.
//
//     Too little fluid: a point with fewer than `minParticles` fluid particles within the
//     radius has no value (NaN). The default is a quarter of the particles a full lattice
//     neighbourhood holds (2D, 2.1 l0: 12 particles, so 3) for the two averages, and 1 for
//     wallSensor (a wall sensor sees at most half a neighbourhood, and one wet particle
//     next to it is a reading).

#include "core/ParticleFields.hpp"
#include "core/Selector.hpp"
#include "core/Types.hpp"
#include "numerics/operators/KernelConstants.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mps::post {

enum class ProbeMethod { weightedAverage, kernelNormalised, wallSensor };

const Selector<ProbeMethod>& probeMethods();  // weightedAverage | kernelNormalised | wallSensor

struct PointSamplerSettings {
    int dimension = 2;
    scalar l0 = 0;
    scalar radius = 0;       // in metres
    ProbeMethod method = ProbeMethod::weightedAverage;
    int minParticles = -1;   // negative: the method's default (see above)
};

class PointSampler {
public:
    PointSampler(std::vector<Vector> points, const PointSamplerSettings& settings);

    const std::vector<Vector>& points() const { return points_; }
    // Samples at these points from the next locate() on (probes moving with a body).
    void moveTo(std::vector<Vector> points) { points_ = std::move(points); }
    const PointSamplerSettings& settings() const { return settings_; }
    int minParticles() const { return minParticles_; }

    // Finds each point's contributing particles and weights for this particle state.
    void locate(const ParticleFields& particles);

    // Whether point i had enough fluid around it at the last locate().
    bool hasValue(std::size_t i) const { return stencils_[i].valid; }

    // The field at every point (NaN, or a vector of NaN, where there is no value).
    std::vector<scalar> sample(const std::vector<scalar>& field) const;
    std::vector<Vector> sample(const std::vector<Vector>& field) const;

private:
    struct Stencil {
        std::vector<std::size_t> particles;
        std::vector<scalar> weights;  // already divided by the normaliser
        bool valid = false;
    };

    template <class T>
    std::vector<T> apply(const std::vector<T>& field, const T& none, const T& zero) const;

    std::vector<Vector> points_;
    PointSamplerSettings settings_;
    int minParticles_ = 1;
    scalar n0_ = 0;
    std::vector<Stencil> stencils_;
};

} // namespace mps::post
