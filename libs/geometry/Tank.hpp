#pragma once
// Description
//     A tank: `min`/`max` bound its inner (fluid) space, and wall particles fill the same
//     lattice just outside it, `layers` thick, on the walled sides, corners included. The
//     first layer (the one l0 from the nearest inner site) is wall type, further layers
//     are dummy type: the standard MPS wall treatment needs two dummy layers (layers 3)
//     for the fluid's number density, the paper's Neumann wall condition none (layers 1),
//     so the case chooses. The tank holds no fluid itself: fill it with fluid boxes.
//
//     y is up in 2D and 3D alike (gravity (0 -9.81 0)): the sides are left/right (x),
//     bottom/top (y) and, in 3D, back/front (z). Walls on open sides are left out; the
//     walls of the other sides end level with the inner space.
//
// Usage (a shape in system/generateDict)
//     tank
//     {
//         type    tank;
//         role    wall;           // a tank is always a wall
//         min     (0 0 0);        // inner space
//         max     (1.61 0.6 0);
//         layers  3;              // required: 1 wall layer + 2 dummy layers
//         top     open;           // open | closed (default open)
//         // or instead of `top`, the walled sides:
//         // sides (left right bottom);   // 3D: also back front
//     }

#include "geometry/Bounds.hpp"
#include "geometry/Shape.hpp"

#include <array>

namespace mps::geometry {

class Tank : public Shape {
public:
    Tank(const std::string& name, const Dictionary& dict, const ShapeContext& context);

    const Bounds& inner() const { return inner_; }
    int layers() const { return layers_; }
    // walled(axis, 0) is the lower side along the axis (left, bottom, back), walled(axis, 1) the upper.
    bool walled(int axis, int side) const { return walled_[axis][side]; }

    Vector lowerCorner() const override { return inner_.min; }
    std::vector<LatticeSite> sites(const Lattice& lattice) const override;
    bool alignedWith(const Lattice& lattice) const override { return onCellFaces(lattice, inner_); }

private:
    int dimension_;
    Bounds inner_;
    int layers_;
    std::array<std::array<bool, 2>, 3> walled_{};
};

} // namespace mps::geometry
