#pragma once
// Description
//     An axis-aligned block of particles: with role fluid every site inside is a fluid
//     particle (a water column), with role wall a wall particle (a solid obstacle; all of
//     them wall type, so a thick obstacle in the standard wall treatment carries more
//     pressure unknowns than it needs). In 3D the z range counts too; in 2D it is ignored.
//
// Usage (a shape in system/generateDict)
//     column
//     {
//         type    box;
//         role    fluid;          // fluid | wall
//         min     (0 0 0);
//         max     (0.6 0.3 0);
//         U       (0 0 0);        // optional
//     }

#include "geometry/Bounds.hpp"
#include "geometry/Shape.hpp"

namespace mps::geometry {

class Box : public Shape {
public:
    Box(const std::string& name, const Dictionary& dict, const ShapeContext& context);

    const Bounds& bounds() const { return bounds_; }

    Vector lowerCorner() const override { return bounds_.min; }
    std::vector<LatticeSite> sites(const Lattice& lattice) const override;
    bool alignedWith(const Lattice& lattice) const override { return onCellFaces(lattice, bounds_); }

private:
    Bounds bounds_;
};

} // namespace mps::geometry
