#pragma once
// Description
//     A 2D polygon: a closed outline through `points` (the last point joins the first; a
//     repeated first point at the end is allowed and dropped), in either orientation,
//     filled (`fill yes`) or a band of wall and dummy layers along its edges (`fill no`,
//     `layers`; see Fill.hpp).
//
//     The outline must have at least 3 points, no repeated consecutive points, a non-zero
//     area, and must not cross or touch itself. Polygons are 2D only (an error in 3D).
//
// Usage (a shape in system/generateDict)
//     wedge
//     {
//         type    polygon;
//         role    wall;                        // fluid | wall
//         points  ((1 0) (1.2 0) (1.1 0.1));
//         fill    yes;                         // yes (default) | no
//         // layers 3;                         // with fill no: the band's thickness
//     }

#include "geometry/Fill.hpp"
#include "geometry/Shape.hpp"

namespace mps::geometry {

class Polygon : public Shape {
public:
    Polygon(const std::string& name, const Dictionary& dict, const ShapeContext& context);

    const std::vector<Vector>& points() const { return points_; }
    bool filled() const { return fill_.filled(); }

    Vector lowerCorner() const override;
    std::vector<LatticeSite> sites(const Lattice& lattice) const override;

    // Twice the signed area: positive for a counter-clockwise outline.
    scalar doubleSignedArea() const;
    // The distance from `point` to the nearest edge.
    scalar distanceToOutline(const Vector& point) const;
    // By crossing number; a point on the outline may come out either way.
    bool encloses(const Vector& point) const;

private:
    void checkOutline(const Dictionary& dict) const;

    std::vector<Vector> points_;
    Fill fill_;
};

} // namespace mps::geometry
