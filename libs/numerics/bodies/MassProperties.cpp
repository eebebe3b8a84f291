#include "numerics/bodies/MassProperties.hpp"

#include "core/Error.hpp"

namespace mps::numerics {

MassProperties massProperties(std::span<const Vector> positions, scalar particleMass, scalar l0, int dimension)
{
    if (positions.empty()) {
        throw Error("cannot compute the mass properties of a body without particles");
    }
    if (dimension != 2 && dimension != 3) {
        throw Error("mass properties: the dimension must be 2 or 3, not " + std::to_string(dimension));
    }
    MassProperties body;
    const auto count = static_cast<scalar>(positions.size());
    body.mass = count * particleMass;
    for (const Vector& x : positions) {
        body.centreOfMass += x;
    }
    body.centreOfMass /= count;

    // Two passes: positions relative to the centre keep the sum free of cancellation.
    for (const Vector& x : positions) {
        const Vector r = x - body.centreOfMass;
        body.inertia += particleMass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    const scalar ml2 = particleMass * l0 * l0;
    const Vector cellInertia = dimension == 3 ? Vector(ml2 / 6, ml2 / 6, ml2 / 6) : Vector(ml2 / 12, ml2 / 12, ml2 / 6);
    body.inertia.diagonal() += count * cellInertia;
    return body;
}

} // namespace mps::numerics
