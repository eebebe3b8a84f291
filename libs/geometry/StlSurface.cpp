#include "geometry/StlSurface.hpp"

#include "geometry/EnclosedSites.hpp"
#include "geometry/PointInput.hpp"
#include "geometry/StlFile.hpp"
#include "geometry/SurfaceDistance.hpp"

#include <cmath>
#include <sstream>

namespace mps::geometry {

namespace {

// The file's surface, checked, scaled and translated.
TriangleSurface readSurface(const Dictionary& dict, const ShapeContext& context)
{
    if (context.dimension != 3) {
        throw dict.error("type", "STL surfaces are 3D only, but the case has dimension " +
                                     std::to_string(context.dimension));
    }
    const std::filesystem::path file = context.caseDirectory / dict.get<std::string>("file");
    const scalar scale = dict.getOrDefault<scalar>("scale", 1);
    if (!(scale > 0) || !std::isfinite(scale)) {
        std::ostringstream message;
        message << "expected a positive factor, found " << scale;
        throw dict.error("scale", message.str());
    }
    const Vector translation = dict.found("translate") ? readPoint(dict, "translate", 3) : Vector::Zero();

    TriangleSurface surface;
    try {
        surface = readStlFile(file);
        surface.checkClosed("STL file '" + file.string() + "'");
    } catch (const Error& error) {
        throw dict.error("file", error.message());
    }
    for (Vector& point : surface.points) {
        point = scale * point + translation;
    }
    return surface;
}

} // namespace

StlSurface::StlSurface(const std::string& name, const Dictionary& dict, const ShapeContext& context)
    : Shape(name, dict, context.dimension, {"file", "scale", "translate", "fill", "layers"}),
      surface_(readSurface(dict, context)),
      bounds_(surface_.bounds()),
      fill_(dict, role(), "STL surface")
{
}

std::vector<LatticeSite> StlSurface::sites(const Lattice& lattice) const
{
    const scalar farthest = std::ldexp(lattice.l0(), 31);
    if ((bounds_.min - lattice.origin()).cwiseAbs().maxCoeff() >= farthest ||
        (bounds_.max - lattice.origin()).cwiseAbs().maxCoeff() >= farthest) {
        throw Error("STL surface '" + name() + "' reaches 2^31 l0 or more from the lattice origin, beyond the "
                    "lattice's indices",
                    where());
    }
    const SurfaceDistance distance(surface_, fill_.reach(lattice));
    std::vector<LatticeSite> sites;
    for (const LatticeIndex& index : enclosedSites(surface_, lattice)) {
        if (const auto type = fill_.typeAt(distance(lattice.centre(index)), lattice, filledType())) {
            sites.push_back({index, *type});
        }
    }
    return sites;
}

} // namespace mps::geometry
