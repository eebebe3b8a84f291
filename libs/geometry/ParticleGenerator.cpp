#include "geometry/ParticleGenerator.hpp"

#include "geometry/PointInput.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <tuple>
#include <unordered_map>

namespace mps::geometry {

namespace {

int readDimension(const Dictionary& dict)
{
    const label dimension = dict.get<label>("dimension");
    if (dimension != 2 && dimension != 3) {
        throw dict.error("dimension", "expected 2 or 3, found " + std::to_string(dimension));
    }
    return static_cast<int>(dimension);
}

scalar readSpacing(const Dictionary& dict)
{
    const scalar l0 = dict.get<scalar>("l0");
    if (!(l0 > 0) || !std::isfinite(l0)) {
        std::ostringstream message;
        message << "expected a positive lattice spacing, found " << l0;
        throw dict.error("l0", message.str());
    }
    return l0;
}

// generateDict lives in <case>/system/: the case is the folder above its folder.
std::filesystem::path caseDirectoryOf(const Dictionary& generateDict)
{
    return std::filesystem::path(generateDict.where().file).parent_path().parent_path();
}

std::vector<std::unique_ptr<Shape>> readShapes(const Dictionary& dict, int dimension)
{
    const ShapeContext context{dimension, caseDirectoryOf(dict)};
    dict.checkKeywords({"l0", "dimension", "origin", "shapes"});
    const Dictionary& shapesDict = dict.subDict("shapes");
    std::vector<std::unique_ptr<Shape>> shapes;
    for (const auto& entry : shapesDict.entries()) {
        if (!entry.isDict()) {
            throw shapesDict.error(entry.keyword(), "expected a shape sub-dictionary "
                                                    "'" + entry.keyword() + " { type ...; role ...; ... }'");
        }
        shapes.push_back(Shape::New(entry.keyword(), entry.dict(), context));
    }
    if (shapes.empty()) {
        throw dict.error("shapes", "expected at least one shape");
    }
    return shapes;
}

Vector readOrigin(const Dictionary& dict, int dimension, const std::vector<std::unique_ptr<Shape>>& shapes)
{
    return dict.found("origin") ? readPoint(dict, "origin", dimension) : shapes.front()->lowerCorner();
}

// Which particle keeps a site that several shapes cover: the higher rank.
int rank(ParticleType type)
{
    switch (type) {
    case ParticleType::fluid: return 0;
    case ParticleType::dummy: return 1;
    case ParticleType::wall: return 2;
    }
    return 0;
}

struct IndexHash {
    std::size_t operator()(const LatticeIndex& index) const
    {
        return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(static_cast<std::uint32_t>(index[0])) << 42) ^
                                          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(index[1])) << 21) ^
                                          static_cast<std::uint64_t>(static_cast<std::uint32_t>(index[2])));
    }
};

struct Occupant {
    ParticleType type;
    std::size_t shape;
};

struct Placed {
    LatticeIndex index;
    Occupant occupant;
};

void checkShapesKept(const std::vector<std::unique_ptr<Shape>>& shapes, const std::vector<ShapeSummary>& summaries,
                     scalar l0)
{
    for (std::size_t s = 0; s < shapes.size(); ++s) {
        const Shape& shape = *shapes[s];
        const ShapeSummary& summary = summaries[s];
        if (summary.covered == 0) {
            std::ostringstream message;
            message << "shape '" << shape.name() << "' holds no lattice site: it is thinner than l0 = " << l0
                    << " or lies between the sites (cell centres) of the lattice";
            throw Error(message.str(), shape.where());
        }
        if (shape.role() == Shape::Role::fluid && summary.kept[0] == 0) {
            throw Error("fluid shape '" + shape.name() + "' keeps no fluid particle: all its " +
                            std::to_string(summary.covered) +
                            " sites are taken by other shapes (walls win over fluid, later fluid over earlier)",
                        shape.where());
        }
    }
}

} // namespace

std::size_t GeneratedParticles::count(ParticleType type) const
{
    const auto& types = fields.type();
    return static_cast<std::size_t>(std::count(types.begin(), types.end(), static_cast<label>(type)));
}

ParticleGenerator::ParticleGenerator(const Dictionary& generateDict)
    : dimension_(readDimension(generateDict)),
      l0_(readSpacing(generateDict)),
      shapes_(readShapes(generateDict, dimension_)),
      lattice_(dimension_, l0_, readOrigin(generateDict, dimension_, shapes_))
{
}

GeneratedParticles ParticleGenerator::generate() const
{
    std::vector<ShapeSummary> summaries;
    std::unordered_map<LatticeIndex, Occupant, IndexHash> occupants;
    for (std::size_t s = 0; s < shapes_.size(); ++s) {
        const Shape& shape = *shapes_[s];
        const auto sites = shape.sites(lattice_);
        summaries.push_back({shape.name(), shape.typeName(), shape.role(), sites.size(), {}});
        for (const auto& site : sites) {
            const auto [place, isNew] = occupants.try_emplace(site.index, Occupant{site.type, s});
            if (!isNew && rank(site.type) >= rank(place->second.type)) {
                place->second = {site.type, s};
            }
        }
    }

    std::vector<Placed> placed;
    placed.reserve(occupants.size());
    for (const auto& [index, occupant] : occupants) {
        placed.push_back({index, occupant});
        ++summaries[occupant.shape].kept[static_cast<std::size_t>(occupant.type)];
    }
    checkShapesKept(shapes_, summaries, l0_);

    // A reproducible order, whatever the hash map's: by shape, then z, y, x.
    std::sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) {
        return std::tie(a.occupant.shape, a.index[2], a.index[1], a.index[0]) <
               std::tie(b.occupant.shape, b.index[2], b.index[1], b.index[0]);
    });

    GeneratedParticles result{lattice_, ParticleFields(placed.size()), std::move(summaries), {}, {}, {}};
    for (const auto& shape : shapes_) {
        if (!shape->alignedWith(lattice_)) {
            result.unaligned.push_back(shape->name());
        }
    }
    // Registered before taking the other fields' references, which a registration may move.
    result.fields.add<label>("shape");
    auto& shapeIndex = result.fields.get<label>("shape");
    auto& position = result.fields.position();
    auto& U = result.fields.U();
    auto& type = result.fields.type();
    for (std::size_t i = 0; i < placed.size(); ++i) {
        const auto& [index, occupant] = placed[i];
        position[i] = lattice_.centre(index);
        U[i] = shapes_[occupant.shape]->U();
        type[i] = static_cast<label>(occupant.type);
        shapeIndex[i] = static_cast<label>(occupant.shape);
    }
    result.boundsMin = result.boundsMax = position.front();
    for (const auto& point : position) {
        result.boundsMin = result.boundsMin.cwiseMin(point);
        result.boundsMax = result.boundsMax.cwiseMax(point);
    }
    return result;
}

CaseLattice caseLattice(const GeneratedParticles& particles)
{
    CaseLattice lattice;
    lattice.dimension = particles.lattice.dimension();
    lattice.l0 = particles.lattice.l0();
    lattice.origin = particles.lattice.origin();
    for (const auto& shape : particles.shapes) {
        lattice.shapes.push_back(shape.name);
    }
    lattice.bounds = {particles.boundsMin, particles.boundsMax};
    return lattice;
}

} // namespace mps::geometry
