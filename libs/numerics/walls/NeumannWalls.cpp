#include "numerics/walls/NeumannWalls.hpp"

#include "numerics/walls/WallNormals.hpp"

#include <limits>

namespace mps::numerics {

namespace {

constexpr auto fluid = static_cast<label>(ParticleType::fluid);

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

// f - a_w of the Neumann condition at wall particle i.
Vector wallForce(const PressureEquationInput& in, std::size_t i)
{
    return in.wallAccelerations.empty() ? in.bodyForce : Vector(in.bodyForce - in.wallAccelerations[i]);
}

// p_w - p_f of the projection form for wall i and its fluid partner f, d = r_w - r_f.
scalar projectionJump(const PressureEquationInput& in, const Vector& n, std::size_t i, std::size_t f,
                      const Vector& away)
{
    const Vector relative = in.velocities[f] - in.velocities[i];
    if (n.isZero()) {
        return in.rho / in.deltaT * relative.dot(away);
    }
    // Only the approach speed across the wall is the pressure's to stop; the tangential
    // pressure gradient is that of rest. With the full relative velocity a fluid sliding
    // past a wall raised rho U (d.t)/dt, several times rho U^2, at every step.
    const Vector force = wallForce(in, i);
    const Vector tangentialForce = force - force.dot(n) * n;
    return in.rho / in.deltaT * relative.dot(n) * away.dot(n) + in.rho * tangentialForce.dot(away);
}

} // namespace

NeumannWalls::NeumannWalls(const Rules& rules, const WallTreatmentSetup& setup)
    : WallTreatment(rules), l0_(setup.l0), projectionForm_(setup.projectionForm)
{
}

void NeumannWalls::setWallPressures(const PressureEquationInput& in, PressureSystem& system)
{
    if (projectionForm_) {
        wallNormals(in.neighbours, in.positions, in.types, l0_, normals_);
    }
    const std::size_t count = in.neighbours.particleCount();
    for (std::size_t i = 0; i < count; ++i) {
        if (!takesPartnerPressure(in.types[i])) {
            continue;
        }
        const std::int64_t f = nearestFluid(in.neighbours, in.types, i);
        if (f < 0 || system.unknownOf[f] < 0) {
            continue;  // a dry wall: p = 0
        }
        const Vector away = in.positions[i] - in.positions[f];
        system.partnerOf[i] = f;
        system.wallJump[i] = projectionForm_ ? projectionJump(in, normals_[i], i, static_cast<std::size_t>(f), away)
                                             : in.rho * wallForce(in, i).dot(away);
    }
}

NeumannWall::NeumannWall(const WallTreatmentSetup& setup)
    //                                   fluid  wall   dummy
    : NeumannWalls(Rules{.interacts = {true, true, false},
                         .countsInNumberDensity = {true, true, false},
                         .mayBeOnSurface = {true, false, false},
                         .covers = {true, true, false},
                         .solvesPressure = {true, false, false},
                         .takesPartnerPressure = {false, true, false}},
                   setup)
{
}

NeumannLayers::NeumannLayers(const WallTreatmentSetup& setup)
    //                                   fluid  wall   dummy
    : NeumannWalls(Rules{.interacts = {true, true, true},
                         .countsInNumberDensity = {true, true, true},
                         .mayBeOnSurface = {true, false, false},
                         .covers = {true, true, true},
                         .solvesPressure = {true, false, false},
                         .takesPartnerPressure = {false, true, true}},
                   setup)
{
}

} // namespace mps::numerics
