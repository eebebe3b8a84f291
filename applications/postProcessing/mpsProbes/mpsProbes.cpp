// Application
//     mpsProbes
//
// Description
//     Runs the post-processing function objects (probes, waveGauges/interfaceHeight,
//     surgeFront) over existing time folders, as OpenFOAM's `postProcess -func`: the
//     functions of controlDict's `functions`, or of the file given by -dict (a file with a
//     `functions { }` dictionary, or with the function dictionaries at its top level).
//     Every selected time is written, whatever the functions' writeControl; output goes to
//     postProcessing/<name>/<first selected time>/, in the same files and layout as the
//     same functions write inside mpsSolve. Function objects that only the solver runs
//     (e.g. solverStatistics) are skipped with a note.
//
// Usage
//     mpsProbes [-case DIR] [-time '0.1,0.2:0.5'] [-latestTime] [-noZero] [-dict FILE] [-threads N]

#include "core/Application.hpp"
#include "core/ControlDict.hpp"
#include "core/TimeFolder.hpp"
#include "core/TimeSelection.hpp"
#include "numerics/solver/Threads.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "post/PostFunctionObjects.hpp"

#include <filesystem>
#include <string>

namespace {

mps::Dictionary readFunctions(const mps::Arguments& args, const mps::Case& simulationCase)
{
    if (!args.has("dict")) {
        return simulationCase.readSystem("controlDict").subDict("functions");
    }
    std::filesystem::path file = args.get<std::string>("dict");
    if (file.is_relative() && !std::filesystem::exists(file)) {
        file = simulationCase.root() / file;
    }
    if (!std::filesystem::exists(file)) {
        throw mps::Error("option -dict: file '" + args.get<std::string>("dict") + "' not found");
    }
    auto dict = mps::Dictionary::readFile(file);
    if (const auto* functions = dict.findDict("functions")) {
        return *functions;
    }
    return dict;
}

} // namespace

int main(int argc, char* argv[])
{
    mps::Application app("mpsProbes", "Runs probes, wave gauges and the surge front over time folders");
    app.addTimeSelection();
    namespace po = boost::program_options;
    app.options().add_options()(
        "dict", po::value<std::string>(), "read the function objects from this file instead of controlDict");

    mps::numerics::addThreadsOption(app);
    return app.run(argc, argv, [](const mps::Arguments& args) {
        mps::logInfo("Threads: " + std::to_string(mps::numerics::configureThreads(args)));
        const mps::Case& simulationCase = args.simulationCase();
        const auto functions = readFunctions(args, simulationCase);

        const auto selected = mps::selectCaseTimes(simulationCase, args.times());

        // The solver's own function objects need its step (neighbours, n*): they run inside
        // mpsSolve only. Anything else unknown is fatal.
        mps::Dictionary postOnly(functions.name(), functions.where());
        for (const auto& entry : functions.entries()) {
            if (entry.isDict() && entry.dict().found("type")) {
                const auto type = entry.dict().get<std::string>("type");
                if (mps::numerics::solverFunctionObjects().has(type)) {
                    mps::logInfo("Skipping " + entry.keyword() + " (type " + type +
                                 " runs inside mpsSolve only)");
                    continue;
                }
            }
            postOnly.add(entry);
        }
        const std::string& startTime = selected.front().name;
        const auto control = mps::ControlDict::read(simulationCase);
        const auto objects =
            mps::numerics::newFunctionObjects(postOnly, mps::post::postFunctionObjects(), simulationCase,
                                              mps::CaseLattice::read(simulationCase), startTime, control.writePrecision);
        if (objects.empty()) {
            mps::logWarning("no post-processing function objects to run");
            return;
        }
        for (const auto& object : objects) {
            mps::logInfo("Function object " + object->name() + " -> postProcessing/" + object->name() + "/" +
                         startTime);
        }

        for (const auto& time : selected) {
            mps::logInfo("Time = " + time.name);
            const auto particles = mps::readTimeFolder(simulationCase, time.name);
            // uniform/time holds the exact time the solver had; the folder name is rounded.
            const auto uniform = mps::readUniformTime(simulationCase, time.name);
            const mps::numerics::ParticleState state{uniform.getOrDefault<mps::scalar>("value", time.value),
                                                     uniform.getOrDefault<mps::label>("index", 0),
                                                     uniform.getOrDefault<mps::scalar>("deltaT", 0), particles};
            for (const auto& object : objects) {
                object->sample(state);
            }
        }
    });
}
