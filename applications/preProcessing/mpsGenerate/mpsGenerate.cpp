// Description
//     mpsGenerate: the initial particles of a case from system/generateDict (the lattice
//     spacing, the dimension and an ordered list of fluid and wall shapes; see
//     libs/geometry/ParticleGenerator.hpp). Writes 0/ (position, U, p, type, shape) in the
//     controlDict's writeFormat and writePrecision (ascii at precision 10 without a
//     controlDict) and constant/lattice (dimension, l0, origin, shape names, bounding box).
//     Everything is generated and checked in memory first, so bad input writes nothing.
//
// Usage
//     mpsGenerate [-case DIR]

#include "core/Application.hpp"
#include "core/ControlDict.hpp"
#include "core/TimeFolder.hpp"
#include "geometry/ClosestPair.hpp"
#include "geometry/ParticleGenerator.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>

namespace {

const char* const description =
    "Generates the initial particles of a case (0/ and constant/lattice) from system/generateDict:\n"
    "\n"
    "    l0          0.005;          // lattice spacing [m], > 0\n"
    "    dimension   2;              // 2 | 3 (y is up)\n"
    "    // origin   (0 0 0);        // lattice cell corner; default the first shape's lower corner\n"
    "    shapes                      // applied in order; the index is each particle's `shape`\n"
    "    {\n"
    "        tank   { type tank; role wall; min (0 0 0); max (1.61 0.6 0);\n"
    "                 layers 3;              // first layer wall, the others dummy\n"
    "                 top open; }            // open | closed, or sides (left right bottom top)\n"
    "        column { type box; role fluid; min (0 0 0); max (0.6 0.3 0); U (0 0 0); }\n"
    "        wedge  { type polygon; role wall; points ((1 0) (1.2 0) (1.1 0.1));  // 2D only\n"
    "                 fill yes; }            // fill no: a band `layers N` thick along the outline\n"
    "        post   { type cylinder; role wall; point1 (1 0 0); point2 (1 0.2 0); radius 0.05; }\n"
    "                                        // 3D; in 2D a disc: centre (1 0.1); radius 0.05;\n"
    "        body   { type stl; role wall; file \"constant/geometry/body.stl\";  // 3D only,\n"
    "                 scale 0.001; translate (0 0 0); fill no; layers 3; }  // closed surfaces\n"
    "    }\n"
    "\n"
    "Particles sit at cell centres (i + 1/2) l0 of one lattice. Where shapes overlap, wall\n"
    "beats dummy beats fluid, and among equals the later shape wins. 0/ is written in\n"
    "system/controlDict's writeFormat and writePrecision (ascii, precision 10 without one).";

struct Output {
    mps::TimeFolderWriteOptions options;
    std::string origin;  // where the settings come from, for the log
};

Output outputSettings(const mps::Case& simulationCase)
{
    if (!std::filesystem::exists(simulationCase.system() / "controlDict")) {
        return {{mps::WriteFormat::ascii, 10}, "no system/controlDict"};
    }
    const auto control = mps::ControlDict::read(simulationCase);
    return {{control.writeFormat, control.writePrecision}, "system/controlDict"};
}

std::string str(const mps::Vector& v, int dimension)
{
    std::ostringstream out;
    out << '(' << v.x() << ' ' << v.y();
    if (dimension == 3) {
        out << ' ' << v.z();
    }
    out << ')';
    return out.str();
}

void logSummary(const mps::geometry::GeneratedParticles& particles)
{
    const int dimension = particles.lattice.dimension();
    std::ostringstream lattice;
    lattice << "Lattice: " << dimension << "D, l0 " << particles.lattice.l0() << ", origin "
            << str(particles.lattice.origin(), dimension);
    mps::logInfo(lattice.str());
    mps::logInfo("Shapes (applied in order; wall > dummy > fluid, later wins among equals):");
    for (std::size_t s = 0; s < particles.shapes.size(); ++s) {
        const auto& shape = particles.shapes[s];
        std::ostringstream line;
        line << "    " << s << ' ' << std::left << std::setw(12) << shape.name << std::setw(8) << shape.type
             << std::setw(6) << mps::geometry::Shape::roles().nameOf(shape.role) << "  fluid " << shape.kept[0] << ", wall "
             << shape.kept[1] << ", dummy " << shape.kept[2];
        if (shape.lost() > 0) {
            line << " (" << shape.lost() << " of its " << shape.covered << " sites taken by other shapes)";
        }
        mps::logInfo(line.str());
    }
    std::ostringstream totals;
    totals << "Particles: " << particles.fields.size() << " (fluid " << particles.count(mps::ParticleType::fluid)
           << ", wall " << particles.count(mps::ParticleType::wall) << ", dummy "
           << particles.count(mps::ParticleType::dummy) << ")";
    mps::logInfo(totals.str());
    mps::logInfo("Bounding box: " + str(particles.boundsMin, dimension) + " " + str(particles.boundsMax, dimension));
    for (const auto& name : particles.unaligned) {
        mps::logWarning("shape '" + name + "' has corners off the lattice's cell faces: it holds the sites whose "
                        "centres lie inside it, not (max - min)/l0 per axis");
    }
}

// Lattice sites are distinct, so this only fails on a bug; checked before anything is written.
void assertSpacing(const mps::geometry::GeneratedParticles& particles)
{
    const mps::scalar l0 = particles.lattice.l0();
    const auto& position = particles.fields.position();
    if (const auto pair = mps::geometry::closestPair(position, 0.999 * l0); pair.found) {
        std::ostringstream message;
        message << "internal error: particles " << pair.first << " and " << pair.second << " are "
                << pair.distance / l0 << " l0 apart, closer than 0.999 l0";
        throw mps::Error(message.str());
    }
}

// Ascii rounds positions to writePrecision significant digits; warn when that could bring
// neighbours visibly closer than l0.
void warnAboutRounding(const mps::geometry::GeneratedParticles& particles, const mps::TimeFolderWriteOptions& options)
{
    if (options.format != mps::WriteFormat::ascii) {
        return;
    }
    const mps::scalar largest =
        std::max(particles.boundsMin.cwiseAbs().maxCoeff(), particles.boundsMax.cwiseAbs().maxCoeff());
    const mps::scalar rounding = 0.5 * largest * std::pow(10.0, 1 - options.precision);
    if (rounding > 1e-4 * particles.lattice.l0()) {
        std::ostringstream message;
        message << "writePrecision " << options.precision << " rounds positions by up to "
                << rounding / particles.lattice.l0() << " l0; a higher writePrecision keeps the lattice exact";
        mps::logWarning(message.str());
    }
}

} // namespace

int main(int argc, char* argv[])
{
    mps::Application app("mpsGenerate", description);
    return app.run(argc, argv, [](const mps::Arguments& args) {
        const mps::Case& simulationCase = args.simulationCase();
        const mps::geometry::ParticleGenerator generator(simulationCase.readSystem("generateDict"));
        const mps::geometry::GeneratedParticles particles = generator.generate();
        assertSpacing(particles);
        const Output output = outputSettings(simulationCase);
        logSummary(particles);
        warnAboutRounding(particles, output.options);

        mps::logInfo("Writing 0/ (" + std::string(output.options.format == mps::WriteFormat::ascii ? "ascii" : "binary") +
                     ", precision " + std::to_string(output.options.precision) + ", from " + output.origin +
                     ") and constant/lattice");
        mps::writeTimeFolder(simulationCase, "0", particles.fields, mps::Dictionary(), output.options);
        mps::geometry::caseLattice(particles).write(simulationCase);
    });
}
