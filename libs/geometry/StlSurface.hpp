#pragma once
// Description
//     The solid a closed triangulated surface bounds, read from an STL file (ascii or
//     binary; StlFile.hpp), 3D only: filled (`fill yes`) or a band of wall and dummy
//     layers inside the surface along it (`fill no`, `layers`; see Fill.hpp). `file` is
//     relative to the case directory (conventionally constant/geometry/); `scale`
//     multiplies the file's coordinates (0.001 for a file in mm), then `translate` moves
//     them.
//
//     The surface must hold triangles, be closed and be consistently oriented (every edge
//     shared by exactly two triangles that run along it in opposite directions; either
//     orientation will do), or the shape is an error naming the file, the fault and an
//     edge at fault. It should not cross itself (not checked). A site is inside when its
//     column crosses the surface an odd number of times below it, counted exactly at the
//     surface's edges and corners (EnclosedSites.hpp), so a shell inside another makes a
//     hollow solid; its depth below the surface is its distance to the nearest triangle.
//
// Usage (a shape in system/generateDict)
//     obstacle
//     {
//         type      stl;
//         role      wall;                              // fluid | wall
//         file      "constant/geometry/obstacle.stl";
//         scale     0.001;                             // optional (default 1)
//         translate (0.8 0 0.2);                       // optional (default (0 0 0))
//         fill      yes;                               // yes (default) | no
//         // layers 3;                                 // with fill no: the band's thickness
//     }

#include "core/Bounds.hpp"
#include "geometry/Fill.hpp"
#include "geometry/Shape.hpp"
#include "geometry/TriangleSurface.hpp"

namespace mps::geometry {

class StlSurface : public Shape {
public:
    StlSurface(const std::string& name, const Dictionary& dict, const ShapeContext& context);

    // Scaled and translated.
    const TriangleSurface& surface() const { return surface_; }
    bool filled() const { return fill_.filled(); }

    Vector lowerCorner() const override { return bounds_.min; }
    std::vector<LatticeSite> sites(const Lattice& lattice) const override;

private:
    TriangleSurface surface_;
    Bounds bounds_;
    Fill fill_;
};

} // namespace mps::geometry
