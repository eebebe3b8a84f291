#pragma once
// Description
//     The paper's Neumann wall condition, n.grad p = rho n.(f - a_wall): each wall particle
//     w it applies to takes the pressure of its nearest fluid particle f plus a jump,
//         p_w - p_f = rho (f - a_wall).(r_w - r_f)
//     (f: body force per unit mass; a_wall: the wall particle's own acceleration, zero for
//     walls at rest, the step's for a prescribed motion and the last step's for a floating
//     body, models/RigidBodies.hpp). In
//     the projection form (pressureEquation divergenceSource yes) the pressure stops the
//     relative velocity across the wall, of normal n (WallNormals.hpp), and is
//     hydrostatic-like along it,
//         p_w - p_f = (rho/dt) ((u*_f - u_w).n) (d.n) + rho (f_t.d),
//     d = r_w - r_f, f_t = (f - a_wall) - ((f - a_wall).n) n, so the fluid slides along a
//     wall without raising its pressure; where no normal is known (a corner),
//     p_w - p_f = (rho/dt) (u*_f - u_w).d. A wall particle with no fluid neighbour, or whose
//     nearest fluid particle is on the free surface (a dry wall), keeps p = 0: extrapolated
//     upwards from p_f = 0 it would be negative and suck the water line towards the wall.
//     The wall pressures are not unknowns: assemblePressureSystem substitutes them into the
//     fluid rows, so the matrix is not symmetric.
//       NeumannWall    `neumann`: the first wall layer; dummies take no part at all
//       NeumannLayers  `neumannLayers`: every wall layer, dummies included, all counting in
//                      the number density and the operators, so fluid beside a wall keeps
//                      the full neighbourhood a single layer cannot give the 4 l0 Laplacian

#include "numerics/walls/WallTreatment.hpp"

#include <vector>

namespace mps::numerics {

class NeumannWalls : public WallTreatment {
public:
    void setWallPressures(const PressureEquationInput& in, PressureSystem& system) override;

protected:
    NeumannWalls(const Rules& rules, const WallTreatmentSetup& setup);

private:
    scalar l0_;
    bool projectionForm_;
    std::vector<Vector> normals_;  // of the wall particles, for the projection form
};

class NeumannWall final : public NeumannWalls {
public:
    explicit NeumannWall(const WallTreatmentSetup& setup);
};

class NeumannLayers final : public NeumannWalls {
public:
    explicit NeumannLayers(const WallTreatmentSetup& setup);
};

} // namespace mps::numerics
