#include "post/FreeSurfaceMarker.hpp"

#include "mps/FreeSurface.hpp"
#include "mps/KernelConstants.hpp"
#include "mps/NeighbourSearch.hpp"
#include "mps/Operators.hpp"

namespace mps {

std::vector<std::uint8_t> markFreeSurface(const ParticleFields& particles, const MpsSchemes& schemes,
                                          int dimension, scalar l0)
{
    const auto kernel = KernelConstants::make(dimension, l0, schemes.radii);
    NeighbourSearchSettings searchSettings;
    searchSettings.dimension = dimension;
    searchSettings.l0 = l0;
    searchSettings.radius = kernel.maxRadius();
    const auto search = NeighbourSearch::New("cellLinked", searchSettings);
    search->update(particles.position());
    const NeighbourList& list = search->neighbours();

    const std::size_t count = particles.size();
    const auto& type = particles.type();
    const bool dummiesCount = schemes.wallBoundary == WallBoundary::dummyParticles;
    std::vector<std::uint8_t> fluid(count);
    std::vector<std::uint8_t> counted(count);
    for (std::size_t i = 0; i < count; ++i) {
        fluid[i] = type[i] == static_cast<label>(ParticleType::fluid);
        counted[i] = dummiesCount || type[i] != static_cast<label>(ParticleType::dummy);
    }
    std::vector<scalar> n(count, 0);
    numberDensity(list, kernel.reNumberDensity, counted, n);

    std::vector<std::uint8_t> flags(count, 0);
    detectFreeSurface(schemes.freeSurface, kernel, list, particles.position(), n, fluid, counted, flags);
    return flags;
}

} // namespace mps
