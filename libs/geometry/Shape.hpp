#pragma once
// Description
//     A region of system/generateDict that the generator fills with particles on the shared
//     lattice. Each shape is a sub-dictionary of `shapes`, named by its keyword, with the
//     entries every shape has,
//         type    box | tank | polygon | cylinder | stl;
//         role    fluid | wall;       // a tank is always a wall
//         U       (0 0 0);            // initial velocity, optional (default zero)
//     and the entries of its type (see Box.hpp, Tank.hpp, Polygon.hpp, Cylinder.hpp,
//     StlSurface.hpp). Unknown keywords and types are errors that suggest the closest valid
//     spelling.
//
//     A shape only says which lattice sites it covers and which particle type it puts on
//     each; how overlapping shapes are resolved is the generator's rule (ParticleGenerator.hpp).

#include "core/Dictionary.hpp"
#include "core/ParticleFields.hpp"
#include "core/Selector.hpp"
#include "geometry/Lattice.hpp"

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace mps::geometry {

struct LatticeSite {
    LatticeIndex index;
    ParticleType type;
};

// What a shape may need of the case besides its own entries.
struct ShapeContext {
    int dimension = 2;  // 2 | 3
    // Files a shape reads (an STL surface's) are relative to it.
    std::filesystem::path caseDirectory;
};

class Shape {
public:
    enum class Role { fluid, wall };

    virtual ~Shape() = default;

    const std::string& name() const { return name_; }
    const std::string& typeName() const { return typeName_; }
    Role role() const { return role_; }
    const Vector& U() const { return U_; }
    // Where the shape's sub-dictionary starts, for errors found after reading.
    const SourcePosition& where() const { return where_; }

    // The lower corner of the shape's bounding box (a tank's: of its inner space); the
    // first shape's aligns the lattice unless generateDict gives an origin.
    virtual Vector lowerCorner() const = 0;

    // Every site the shape covers, each once, with the particle type it puts there.
    virtual std::vector<LatticeSite> sites(const Lattice& lattice) const = 0;

    // False when the shape's corners are off the lattice's cell faces, so it holds fewer or
    // more sites than its size suggests (worth a warning). Outlines such as polygons have
    // no such expectation.
    virtual bool alignedWith(const Lattice&) const { return true; }

    // Builds the shape of `dict` (the sub-dictionary `name` of `shapes`) by its `type`.
    static std::unique_ptr<Shape> New(const std::string& name, const Dictionary& dict, const ShapeContext& context);
    using Constructor = Factory<Shape, const std::string&, const Dictionary&, const ShapeContext&>;
    static const Selector<Constructor::Function>& types();  // box | tank | polygon | cylinder | stl
    static const Selector<Role>& roles();                   // fluid | wall

protected:
    // Reads type, role and U, and checks that `dict` holds no keywords but those and
    // `ownKeywords`.
    Shape(const std::string& name, const Dictionary& dict, int dimension,
          std::initializer_list<std::string_view> ownKeywords);

    // The particle type the role puts on a filled site.
    ParticleType filledType() const { return role_ == Role::fluid ? ParticleType::fluid : ParticleType::wall; }

private:
    std::string name_;
    std::string typeName_;
    Role role_;
    Vector U_;
    SourcePosition where_;
};

} // namespace mps::geometry
