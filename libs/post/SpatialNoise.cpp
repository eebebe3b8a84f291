#include "post/SpatialNoise.hpp"

#include "numerics/neighbours/NeighbourSearch.hpp"
#include "numerics/operators/Kernel.hpp"
#include "numerics/operators/KernelConstants.hpp"

#include <algorithm>
#include <cmath>

namespace mps::post {

SpatialNoise::SpatialNoise(const numerics::FunctionObjectSetup& setup)
    : FunctionObject(setup),
      dict_(setup.dict),
      folder_(setup.outputFolder()),
      precision_(setup.writePrecision),
      field_(setup.dict.get<std::string>("field")),
      dimension_(setup.lattice.dimension),
      l0_(setup.lattice.l0)
{
    auto keywords = FunctionObject::commonKeywords();
    keywords.insert(keywords.end(), {"field", "radius", "minNeighbours"});
    dict_.checkKeywords(keywords);
    const scalar radius = dict_.getOrDefault<scalar>("radius", 2.1);
    if (!(radius > 1)) {
        throw dict_.error("radius", "expected a radius above 1 (in units of l0), so that nearest neighbours count");
    }
    radius_ = radius * l0_;
    const int full = numerics::latticeNeighbourCount(dimension_, radius);
    minNeighbours_ = dict_.getOrDefault<int>("minNeighbours", (2 * full) / 3);
    if (minNeighbours_ < 1) {
        throw dict_.error("minNeighbours", "expected at least 1");
    }
}

SpatialNoise::Figure SpatialNoise::measure(const ParticleFields& particles) const
{
    if (!particles.has(field_) || particles.kind(field_) != FieldKind::scalar) {
        throw dict_.error("field", "'" + field_ + "' is not a scalar field of the particles");
    }
    const numerics::NeighbourList list = numerics::neighboursOnce(particles.position(), dimension_, l0_, radius_);

    const auto& phi = particles.get<scalar>(field_);
    const auto& types = particles.type();
    const std::vector<label>* surface = particles.has("freeSurface") ? &particles.get<label>("freeSurface") : nullptr;
    constexpr auto fluid = static_cast<label>(ParticleType::fluid);
    Figure figure;
    scalar sum2 = 0;
    for (std::size_t i = 0; i < particles.size(); ++i) {
        if (types[i] != fluid || (surface && (*surface)[i])) {
            continue;
        }
        scalar weights = 0;
        scalar weighted = 0;
        int neighbours = 0;
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            const auto j = list.indices[k];
            if (types[j] != fluid) {
                continue;
            }
            const scalar w = numerics::weight(list.distances[k], radius_);
            weights += w;
            weighted += w * phi[j];
            ++neighbours;
        }
        if (neighbours < minNeighbours_) {
            continue;
        }
        const scalar deviation = phi[i] - weighted / weights;
        sum2 += deviation * deviation;
        figure.largest = std::max(figure.largest, std::abs(deviation));
        ++figure.particles;
    }
    figure.rms = figure.particles > 0 ? std::sqrt(sum2 / static_cast<scalar>(figure.particles)) : 0;
    return figure;
}

void SpatialNoise::sample(const numerics::ParticleState& state)
{
    const Figure figure = measure(state.particles);
    if (!file_) {
        file_ = std::make_unique<SampleFile>(
            folder_ / "spatialNoise",
            std::vector<std::string>{"Deviation of " + field_ + " from the weighted mean of its fluid neighbours "
                                     "within " + formatValue(radius_, precision_) + " m, over interior fluid "
                                     "particles (at least " + std::to_string(minNeighbours_) + " fluid neighbours)"},
            std::vector<std::string>{"rms", "largest", "particles"}, precision_);
    }
    file_->writeRow(state.time,
                    std::vector<scalar>{figure.rms, figure.largest, static_cast<scalar>(figure.particles)});
}

} // namespace mps::post
