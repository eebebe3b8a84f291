// Application
//     mpsFreeSurface
//
// Description
//     For each selected time folder:
//     - marks the free-surface particles with the solver's detection (numberDensity or
//       coveredCircle, settings from system/mpsSchemes; -method overrides the choice) and
//       writes them as the label field `freeSurface_<method>` (1 on the surface, 0
//       elsewhere) into the time folder, rewritten atomically with all its fields and
//       uniform/time, in controlDict's writeFormat, so mpsToVTK shows it. The name keeps
//       the solver's own `freeSurface` field (flags of the predicted positions) intact and
//       lets both methods be compared side by side;
//     - writes the surface as an ordered outline (post/SurfaceOutline.hpp) to
//       postProcessing/freeSurface/<time>/outline.csv and outline.vtp (points in 3D),
//       indexed by postProcessing/freeSurface/outline.vtp.series and outline.pvd for
//       ParaView (vtk/TimeSeriesIndex.hpp);
//     - appends the surge front and the column height at the left wall
//       (post/SurgeFront.hpp) to postProcessing/freeSurface/<first time>/surgeFront
//       (`# Time front height`, the probes layout);
//     - in 3D, the water as a closed triangle mesh (vtk/WaterSurface.hpp) to
//       postProcessing/freeSurface/<time>/surface.vtp, indexed by surface.vtp.series and
//       surface.pvd.
//
// Usage
//     mpsFreeSurface [-case DIR] [-time '0.1,0.2:0.5'] [-latestTime] [-noZero]
//                    [-method numberDensity|coveredCircle] [-threads N]

#include "core/Application.hpp"
#include "core/ControlDict.hpp"
#include "core/TimeFolder.hpp"
#include "core/TimeSelection.hpp"
#include "numerics/solver/Threads.hpp"
#include "core/CaseLattice.hpp"
#include "numerics/solver/MpsSchemes.hpp"
#include "post/FreeSurfaceMarker.hpp"
#include "post/SurfaceOutline.hpp"
#include "post/SurgeFront.hpp"
#include "post/SurgeFrontFunction.hpp"
#include "vtk/TimeSeriesIndex.hpp"
#include "vtk/WaterSurface.hpp"

#include <filesystem>
#include <string>

namespace {

mps::numerics::MpsSchemes readSchemes(const mps::Arguments& args, const mps::Case& simulationCase)
{
    const bool given = std::filesystem::exists(simulationCase.system() / "mpsSchemes");
    auto schemes = mps::numerics::MpsSchemes::read(given ? simulationCase.readSystem("mpsSchemes")
                                                         : mps::Dictionary("mpsSchemes"));
    if (args.has("method")) {
        schemes.freeSurface.scheme =
            mps::numerics::freeSurfaceSchemes().select(args.get<std::string>("method"), "option -method");
    }
    return schemes;
}

} // namespace

int main(int argc, char* argv[])
{
    mps::Application app("mpsFreeSurface",
                         "Marks free-surface particles, writes the surface outline and the surge front");
    app.addTimeSelection();
    namespace po = boost::program_options;
    app.options().add_options()(
        "method", po::value<std::string>(),
        "free-surface detection: numberDensity or coveredCircle (default: system/mpsSchemes)");

    mps::numerics::addThreadsOption(app);
    return app.run(argc, argv, [](const mps::Arguments& args) {
        mps::logInfo("Threads: " + std::to_string(mps::numerics::configureThreads(args)));
        const mps::Case& simulationCase = args.simulationCase();
        const auto lattice = mps::CaseLattice::read(simulationCase);
        const auto schemes = readSchemes(args, simulationCase);
        const auto control = mps::ControlDict::read(simulationCase);
        const mps::TimeFolderWriteOptions writeOptions{control.writeFormat, control.writePrecision};

        const auto selected = mps::selectCaseTimes(simulationCase, args.times());
        const std::string method = mps::numerics::freeSurfaceSchemes().nameOf(schemes.freeSurface.scheme);
        const std::string fieldName = "freeSurface_" + method;
        mps::logInfo("Free surface by " + method + ", written as the field " + fieldName);

        const auto output = simulationCase.postProcessing() / "freeSurface";
        auto frontFile = mps::post::newSurgeFrontFile(output / selected.front().name / "surgeFront",
                                                control.writePrecision);
        const mps::post::SurgeFrontSettings frontSettings{lattice.dimension, lattice.l0, 0};
        // The indexes keep the times earlier runs wrote.
        auto outlines = mps::vtk::TimeSeriesIndex::read(output, "outline", "vtp");
        auto surfaces = mps::vtk::TimeSeriesIndex::read(output, "surface", "vtp");

        for (const auto& time : selected) {
            auto particles = mps::readTimeFolder(simulationCase, time.name);
            const auto uniform = mps::readUniformTime(simulationCase, time.name);
            const mps::scalar value = uniform.getOrDefault<mps::scalar>("value", time.value);

            const auto flags = mps::post::markFreeSurface(particles, schemes, lattice.dimension, lattice.l0);
            mps::LabelField marks(flags.begin(), flags.end());
            std::size_t surfaceCount = 0;
            for (const auto flag : flags) {
                surfaceCount += flag;
            }
            particles.insert(fieldName, std::move(marks));
            mps::writeTimeFolder(simulationCase, time.name, particles, uniform, writeOptions);

            const auto outline = mps::post::orderSurface(particles, flags, lattice.dimension, 2.1 * lattice.l0);
            mps::post::writeOutlineCsv(outline, output / time.name / "outline.csv", control.writePrecision);
            mps::post::writeOutlineVtp(outline, output / time.name / "outline.vtp", control.writePrecision);
            outlines.insert(time.name + "/outline.vtp", value);

            std::string meshNote;
            if (lattice.dimension == 3) {
                std::vector<mps::Vector> fluid;
                for (std::size_t i = 0; i < particles.size(); ++i) {
                    if (particles.isFluid(i)) {
                        fluid.push_back(particles.position()[i]);
                    }
                }
                const auto mesh = mps::vtk::waterSurface(fluid, lattice.l0);
                mps::vtk::writeWaterSurface(mesh, output / time.name / "surface.vtp");
                surfaces.insert(time.name + "/surface.vtp", value);
                const auto size = mps::vtk::measure(mesh);
                meshNote = ", water surface " + std::to_string(size.triangles) + " triangles enclosing " +
                           std::to_string(size.volume) + " m3";
            }

            const auto front = mps::post::measureSurgeFront(particles, frontSettings);
            frontFile->writeRow(value, std::vector<mps::scalar>{front.front, front.height});

            // In 3D the outline is the surface particles themselves (post/SurfaceOutline.hpp).
            const std::string outlineNote =
                lattice.dimension == 2 ? ", " + std::to_string(outline.chains.size()) + " outline chains" : "";
            mps::logInfo("Time = " + time.name + ": " + std::to_string(surfaceCount) + " free-surface particles" +
                         outlineNote + ", front " + std::to_string(front.front) + " m, height " +
                         std::to_string(front.height) + " m" + meshNote);
        }
        outlines.removeMissing();
        outlines.write();
        if (lattice.dimension == 3) {
            surfaces.removeMissing();
            surfaces.write();
        }
    });
}
