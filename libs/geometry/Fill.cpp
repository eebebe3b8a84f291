#include "geometry/Fill.hpp"

namespace mps::geometry {

Fill::Fill(const Dictionary& dict, Shape::Role role, const std::string& shapeNoun)
{
    if (dict.getOrDefault<bool>("fill", true)) {
        if (dict.found("layers")) {
            throw dict.error("layers", "'layers' sets the band of an unfilled " + shapeNoun +
                                           " (fill no); a filled " + shapeNoun + " has none");
        }
        return;
    }
    if (role == Shape::Role::fluid) {
        throw dict.error("fill", "a fluid " + shapeNoun + " must be filled (fill yes): a band of particles "
                                 "along the outline is a wall");
    }
    bandLayers_ = dict.get<int>("layers");
    if (*bandLayers_ < 1) {
        throw dict.error("layers", "expected at least 1 layer, found " + std::to_string(*bandLayers_));
    }
}

scalar Fill::reach(const Lattice& lattice) const
{
    // A filled shape only tells sites within the tolerance apart; l0 is ample.
    return bandLayers_ ? *bandLayers_ * lattice.l0() : lattice.l0();
}

std::optional<ParticleType> Fill::typeAt(scalar depth, const Lattice& lattice, ParticleType filledType) const
{
    if (depth <= lattice.tolerance()) {
        return std::nullopt;
    }
    if (!bandLayers_) {
        return filledType;
    }
    if (depth >= *bandLayers_ * lattice.l0() - lattice.tolerance()) {
        return std::nullopt;
    }
    return depth < lattice.l0() - lattice.tolerance() ? ParticleType::wall : ParticleType::dummy;
}

} // namespace mps::geometry
