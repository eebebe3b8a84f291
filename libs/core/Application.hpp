#pragma once
// Description
//     The command-line conventions every tool shares. Options are declared with
//     Boost.ProgramOptions and accepted in OpenFOAM's single-dash spelling (`-case DIR`,
//     `-help`, `-latestTime`) as well as with two dashes. An unknown option prints the
//     message and the usage and exits with 1. A short banner (tool, version, case, date,
//     host, PID) opens the log; every Error or std::exception escaping the tool is printed
//     once as `--> FATAL ERROR: ...` (with the file and line it concerns) and exits with 1.
//     `-help` prints the usage and `-version` the version, both exiting with 0. Options
//     cannot be abbreviated. A lone dash before a digit or a point is a negative number
//     (`-scale -1.5`), not an option. The case directory is opened inside run(), so a
//     missing one is a FATAL ERROR like any other.
//
// Usage
//     int main(int argc, char* argv[])
//     {
//         mps::Application app("mpsToVTK", "Converts time folders to VTK XML files");
//         app.addTimeSelection();
//         app.options().add_options()("ascii", "write ASCII VTK files");
//         return app.run(argc, argv, [&](const mps::Arguments& args) {
//             ... args.simulationCase(), args.times(), args.has("ascii") ...
//         });
//     }

#include "core/Case.hpp"
#include "core/TimeSelection.hpp"

#include <boost/program_options.hpp>

#include <functional>
#include <optional>
#include <string>

namespace mps {

class Arguments {
public:
    Arguments(boost::program_options::variables_map values, std::optional<Case> simulationCase,
              TimeSelectionOptions times);

    // The case named by -case (default: the current directory).
    const Case& simulationCase() const;
    const TimeSelectionOptions& times() const { return times_; }
    bool has(const std::string& option) const { return values_.count(option) > 0; }
    // The value of an option; one that was not given (and has no default) is an Error.
    template <class T> T get(const std::string& option) const
    {
        if (!has(option)) {
            throw Error("option -" + option + " is required but was not given");
        }
        return values_[option].as<T>();
    }
    const boost::program_options::variables_map& values() const { return values_; }

private:
    boost::program_options::variables_map values_;
    std::optional<Case> case_;
    TimeSelectionOptions times_;
};

class Application {
public:
    Application(std::string tool, std::string description);

    // Tool-specific options; `-case`, `-help` and `-version` are always there.
    boost::program_options::options_description& options() { return options_; }
    // Adds -time, -latestTime and -noZero.
    void addTimeSelection();
    // Tools that do not work on a case (none yet) can switch -case off.
    void withoutCase() { needsCase_ = false; }
    // Adds -parallel (a run on the processes mpirun starts). When it is given, `start`
    // joins them before the banner and says whether this process logs (the master);
    // the others' standard output is discarded. A fatal error then calls `abort`, which
    // stops every process (the others could wait for this one forever).
    struct ParallelStart {
        std::function<bool()> start;
        std::function<void()> abort;
    };
    void addParallelOption(ParallelStart parallel);

    // Parses, prints the banner, runs `body`, and turns every escaping error into
    // `--> FATAL ERROR` and exit code 1. Returns the process exit code.
    int run(int argc, char* argv[], const std::function<void(const Arguments&)>& body);

    const std::string& tool() const { return tool_; }

private:
    std::string tool_;
    std::string description_;
    boost::program_options::options_description options_;
    bool timeSelection_ = false;
    bool needsCase_ = true;
    std::optional<ParallelStart> parallel_;
};

// The suite's version string, e.g. "0.1.0".
const char* version();

// Log line helpers so every tool's output reads alike ("Time = 0.01", "    key: value").
void logInfo(const std::string& line);
void logWarning(const std::string& line, const SourcePosition& where = {});

} // namespace mps
