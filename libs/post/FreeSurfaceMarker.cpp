#include "post/FreeSurfaceMarker.hpp"

#include "numerics/freeSurface/FreeSurface.hpp"
#include "numerics/operators/KernelConstants.hpp"
#include "numerics/neighbours/NeighbourSearch.hpp"
#include "numerics/operators/Operators.hpp"

namespace mps::post {

std::vector<std::uint8_t> markFreeSurface(const ParticleFields& particles, const numerics::MpsSchemes& schemes,
                                          int dimension, scalar l0)
{
    const auto kernel = numerics::KernelConstants::make(dimension, l0, schemes.radii);
    const numerics::NeighbourList list =
        numerics::neighboursOnce(particles.position(), dimension, l0, kernel.maxRadius());

    // The solver's wall treatment decides who counts in n and covers circles.
    const auto walls = schemes.wallBoundary({l0, schemes.divergenceSource});
    walls->updateMasks(particles.type());
    const std::size_t count = particles.size();
    std::vector<scalar> n(count, 0);
    numerics::numberDensity(list, kernel.reNumberDensity, walls->numberDensity(), n);

    std::vector<std::uint8_t> flags(count, 0);
    numerics::detectFreeSurface(schemes.freeSurface, kernel, list, particles.position(), n, walls->fluid(),
                                walls->cover(), walls->fluid(), flags);
    return flags;
}

} // namespace mps::post
