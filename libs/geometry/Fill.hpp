#pragma once
// Description
//     How a closed shape (a polygon, a cylinder, an STL surface) puts particles on the sites
//     inside its outline, as its entries `fill` and `layers` say. `fill yes` (the default)
//     puts the role's particle on every site inside (role fluid or wall; a wall fill is all
//     wall type, like a wall box); `fill no` (role wall only) puts a band of particles
//     inside the outline along it: the sites closer than `layers` l0 to the outline, those
//     closer than l0 wall type and the deeper ones dummy, as a tank's layers, so a hollow
//     obstacle in the fluid gets the wall treatment the case needs. Either way a site
//     within the lattice's tolerance of the outline is outside.
//
// Usage (entries of a shape in system/generateDict)
//     fill    yes;        // yes (default) | no
//     // layers 3;        // with fill no: the band's thickness in l0
//
// Usage (in a shape)
//     fill_(dict, role(), "polygon")                     // the constructor reads and checks
//     if (const auto type = fill_.typeAt(depth, lattice, filledType())) {
//         sites.push_back({index, *type});
//     }

#include "core/Dictionary.hpp"
#include "core/ParticleFields.hpp"
#include "geometry/Lattice.hpp"
#include "geometry/Shape.hpp"

#include <optional>
#include <string>

namespace mps::geometry {

class Fill {
public:
    // Reads `fill` and `layers` of the shape `dict`; `shapeNoun` names the shape in
    // errors ("a fluid polygon must be filled").
    Fill(const Dictionary& dict, Shape::Role role, const std::string& shapeNoun);

    bool filled() const { return !bandLayers_; }

    // How deep inside a site's depth must be known: a site deeper than this gets what an
    // infinitely deep one gets (the filled type, or nothing beyond a band).
    scalar reach(const Lattice& lattice) const;

    // The particle type of a site `depth` inside the outline (its distance to the outline;
    // zero or negative outside), or nothing for a site the shape leaves empty.
    std::optional<ParticleType> typeAt(scalar depth, const Lattice& lattice, ParticleType filledType) const;

private:
    std::optional<int> bandLayers_;  // set for `fill no`
};

} // namespace mps::geometry
