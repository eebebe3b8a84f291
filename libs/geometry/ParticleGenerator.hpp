#pragma once
// Description
//     system/generateDict turned into the initial particles of a case. The dictionary gives
//     the lattice spacing, the dimension and an ordered list of shapes (Shape.hpp), each a
//     sub-dictionary named by its keyword; the shape's index in that list is the `shape`
//     label of every particle it makes, and constant/lattice lists the names in that order.
//
//     One lattice for all shapes: its origin is `origin` when given, else the lower corner
//     of the first shape (a tank's inner corner, a box's min, a polygon's, cylinder's or
//     STL surface's bounding-box min). Shapes whose corners lie on the lattice's cell faces
//     therefore line up exactly; a shape off the faces still gets only lattice sites, those
//     inside it.
//
//     Files a shape reads (an STL surface's `file`) are relative to the case directory:
//     generateDict is <case>/system/generateDict, so the case is the folder above the one
//     the dictionary was read from.
//
//     Overlaps: shapes are applied in order and every site keeps one particle. A site
//     keeps the particle of the highest kind, wall over dummy over fluid, and among equal
//     kinds the later shape's. So walls win over fluid whatever the order (a column that
//     reaches into a tank wall loses the sites the wall covers), a later fluid box
//     replaces an earlier one where they overlap, and an obstacle's wall layer is never
//     turned into a dummy by a tank's outer layers. As all particles sit on distinct
//     lattice sites, no two are closer than l0.
//
//     Checked before anything is made: l0 > 0, dimension 2 or 3, at least one shape,
//     each shape's entries (Box.hpp, Tank.hpp, Polygon.hpp, Cylinder.hpp, StlSurface.hpp;
//     an STL file is read and checked here too). After the overlaps: every shape covers a
//     lattice site and every fluid shape keeps at least one fluid particle.
//
// Usage (system/generateDict)
//     l0          0.005;          // lattice spacing [m]
//     dimension   2;              // 2 | 3
//     // origin   (0 0 0);        // optional lattice origin (a cell corner)
//     shapes
//     {
//         tank   { type tank; role wall; min (0 0 0); max (1.61 0.6 0); layers 3; top open; }
//         column { type box; role fluid; min (0 0 0); max (0.6 0.3 0); U (0 0 0); }
//         wedge  { type polygon; role wall; points ((1 0) (1.2 0) (1.1 0.1)); fill yes; }
//         drop   { type cylinder; role fluid; centre (1.3 0.4); radius 0.04; }  // 2D: a disc
//         // 3D: pillar { type cylinder; role wall; point1 (1 0 0.2); point2 (1 0.5 0.2); radius 0.05; }
//         // 3D: hull { type stl; role wall; file "constant/geometry/hull.stl"; scale 0.001; }
//     }

#include "core/CaseLattice.hpp"
#include "core/Dictionary.hpp"
#include "core/ParticleFields.hpp"
#include "geometry/Lattice.hpp"
#include "geometry/Shape.hpp"

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace mps::geometry {

struct ShapeSummary {
    std::string name;
    std::string type;
    Shape::Role role = Shape::Role::fluid;
    std::size_t covered = 0;  // lattice sites the shape covers
    std::array<std::size_t, 3> kept{};  // particles it keeps after overlaps, by ParticleType

    std::size_t keptTotal() const { return kept[0] + kept[1] + kept[2]; }
    std::size_t lost() const { return covered - keptTotal(); }  // sites other shapes won
};

struct GeneratedParticles {
    Lattice lattice;
    // position, U, p (zero), type (ParticleType) and shape (index into `shapes`), ordered
    // by shape, then by lattice index (z, y, x).
    ParticleFields fields;
    std::vector<ShapeSummary> shapes;
    Vector boundsMin = Vector::Zero();  // the particles' bounding box
    Vector boundsMax = Vector::Zero();
    // Boxes and tanks whose corners are off the lattice's cell faces.
    std::vector<std::string> unaligned;

    std::size_t count(ParticleType type) const;
};

class ParticleGenerator {
public:
    // Reads and checks the whole dictionary; nothing is generated yet.
    explicit ParticleGenerator(const Dictionary& generateDict);

    int dimension() const { return dimension_; }
    scalar l0() const { return l0_; }
    const Lattice& lattice() const { return lattice_; }
    const std::vector<std::unique_ptr<Shape>>& shapes() const { return shapes_; }

    // Fills the shapes and resolves their overlaps, all in memory; throws when a shape
    // covers no site or a fluid shape keeps no fluid particle.
    GeneratedParticles generate() const;

private:
    int dimension_;
    scalar l0_;
    std::vector<std::unique_ptr<Shape>> shapes_;
    Lattice lattice_;
};

// What constant/lattice records of the generated particles.
CaseLattice caseLattice(const GeneratedParticles& particles);

} // namespace mps::geometry
