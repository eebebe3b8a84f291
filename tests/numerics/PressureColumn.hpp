#pragma once
// A real pressure system for the solver tests: a block of water on a floor, assembled by
// the suite's own Poisson assembly with either wall treatment (tests/numerics and the
// distributed solve of tests/parallel build it the same way).

#include "LatticeHelpers.hpp"

#include "numerics/operators/KernelConstants.hpp"
#include "numerics/operators/Operators.hpp"
#include "numerics/pressure/PressurePoisson.hpp"
#include "numerics/walls/WallTreatment.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace mps::test {

// A block of fluid, 10 x 12 unless given, on a floor of one wall layer and two dummy
// layers, top row flagged as free surface, particles predicted to have fallen by g dt^2.
struct Column {
    scalar l0 = 0.01, rho = 1000, dt = 1e-3;
    std::vector<Vector> x;
    std::vector<label> types;
    KernelConstants kernel = KernelConstants::make(2, 0.01, {2.1, 2.1, 4.0});
    NeighbourList list;
    std::vector<scalar> n;
    std::vector<std::uint8_t> surface;

    explicit Column(int columns = 10, int rows = 12)
    {
        for (int b = -3; b < rows; ++b) {
            for (int a = 0; a < columns; ++a) {
                x.emplace_back((a + 0.5) * l0, (b + 0.5) * l0, 0);
                types.push_back(b >= 0 ? 0 : b == -1 ? 1 : 2);
                if (b >= 0) {
                    x.back().y() -= 9.81 * dt * dt;
                }
            }
        }
        list = bruteForceNeighbours(x, kernel.maxRadius());
        n.resize(x.size());
        numberDensity(list, kernel.reNumberDensity, allOf(x.size()), n);
        surface.assign(x.size(), 0);
        for (std::size_t i = 0; i < x.size(); ++i) {
            surface[i] = types[i] == 0 && x[i].y() > (rows - 1) * l0;
        }
    }

    // With the wall treatment of that name (hydrostatic form of the Neumann condition).
    PressureSystem assemble(const std::string& wallBoundary) const
    {
        PressureSystem system;
        const auto walls = WallTreatment::types().select(wallBoundary, "test")({l0, false});
        walls->updateMasks(types);
        const PressureEquationInput input{list, x, types, n, surface, {}, {}, {}, rho, dt, 1, 0, Vector(0, -9.81, 0), {}};
        assemblePressureSystem(kernel, *walls, input, system);
        return system;
    }
};

} // namespace mps::test
