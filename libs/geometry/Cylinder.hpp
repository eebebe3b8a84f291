#pragma once
// Description
//     A circular cylinder, as OpenFOAM's searchableCylinder and cylinderToCell give it: in
//     3D the axis from `point1` to `point2` (the centres of the end caps) and `radius`.
//     In 2D the axis is normal to the plane, as a cylinder across the one cell thickness
//     of an OpenFOAM 2D mesh is: the shape is the disc of `centre` (x y) and `radius`.
//     Filled (`fill yes`), or a band of wall and dummy layers inside the curved surface
//     and the end caps (the circle in 2D) (`fill no`, `layers`; see Fill.hpp).
//
//     The radius must be positive and, in 3D, point1 and point2 distinct.
//
// Usage (a shape in system/generateDict)
//     pillar                                   // 3D
//     {
//         type    cylinder;
//         role    wall;                        // fluid | wall
//         point1  (0.5 0 0.2);
//         point2  (0.5 0.4 0.2);
//         radius  0.05;
//         fill    yes;                         // yes (default) | no
//         // layers 3;                         // with fill no: the band's thickness
//     }
//     drop { type cylinder; role fluid; centre (0.3 0.5); radius 0.04; U (0 -1); }   // 2D

#include "geometry/Fill.hpp"
#include "geometry/Shape.hpp"

namespace mps::geometry {

class Cylinder : public Shape {
public:
    Cylinder(const std::string& name, const Dictionary& dict, const ShapeContext& context);

    scalar radius() const { return radius_; }
    // The axis's ends; equal (the disc's centre) in 2D.
    const Vector& point1() const { return point1_; }
    const Vector& point2() const { return point2_; }
    bool filled() const { return fill_.filled(); }

    Vector lowerCorner() const override;
    std::vector<LatticeSite> sites(const Lattice& lattice) const override;

    // How far `point` lies inside the surface (its distance to the curved surface or the
    // nearest end cap); negative outside.
    scalar depth(const Vector& point) const;

private:
    // Half the extent of the bounding box along each axis about the axis's ends.
    Vector halfExtent() const;

    int dimension_;
    Vector point1_;
    Vector point2_;
    scalar radius_;
    Fill fill_;
};

} // namespace mps::geometry
