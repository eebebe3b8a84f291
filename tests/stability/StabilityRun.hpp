#pragma once
// Description
//     Runs a reduced copy of a tutorials/stability case with the built tools (through the
//     case's runCase script, as Allreport does) and reads the solverStatistics function
//     object's file, so the tests assert the same figures the stability report tabulates.
//
//     Runs go to the temporary folder (mps-test-stability-<pid>-<case>) and are deleted at
//     the end unless the environment variable MPS_KEEP_RUNS is set.
//
// Usage
//     const auto& run = mps::test::stabilityRun("damBreak", {"-coarsen", "2", "-time", "0.5"});
//     const auto& paper = mps::test::stabilityRun("damBreak", {...}, "paper");
//     REQUIRE(run.exitCode == 0);
//     CHECK(run.min("minPairDistance") > 0.3);

#include "core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace mps::test {

struct StabilityRun {
    std::filesystem::path root;
    int exitCode = -1;
    std::string log;  // log.mpsSolve
    std::map<std::string, scalar> header;  // the '# key value' lines of the statistics
    std::map<std::string, std::vector<scalar>> columns;

    const std::vector<scalar>& column(const std::string& name) const
    {
        const auto found = columns.find(name);
        if (found == columns.end() || found->second.empty()) {
            throw std::runtime_error("no statistics column '" + name + "' in " + root.string());
        }
        return found->second;
    }
    scalar max(const std::string& name) const
    {
        const auto& values = column(name);
        return *std::max_element(values.begin(), values.end());
    }
    scalar min(const std::string& name) const
    {
        const auto& values = column(name);
        return *std::min_element(values.begin(), values.end());
    }
    scalar mean(const std::string& name) const
    {
        const auto& values = column(name);
        scalar sum = 0;
        for (const scalar v : values) {
            sum += v;
        }
        return sum / static_cast<scalar>(values.size());
    }
    std::size_t count(const std::string& name, scalar value) const
    {
        const auto& values = column(name);
        return static_cast<std::size_t>(std::count(values.begin(), values.end(), value));
    }
    bool allFinite() const
    {
        for (const auto& [name, values] : columns) {
            if (name == "energyChange" || name == "speedRatio") {
                continue;  // NaN by design without gravity or initial energy
            }
            if (name == "minPairDistance") {  // inf by design when no two are neighbours
                if (std::any_of(values.begin(), values.end(), [](scalar v) { return std::isnan(v); })) {
                    return false;
                }
                continue;
            }
            if (!std::all_of(values.begin(), values.end(), [](scalar v) { return std::isfinite(v); })) {
                return false;
            }
        }
        return true;
    }
    // The end of the solver log, for INFO.
    std::string logTail() const { return log.substr(log.size() > 2500 ? log.size() - 2500 : 0); }
};

inline std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// A number of the statistics file (nan and inf included); anything else, or a missing
// value, is an error naming the file, the line and the column.
inline scalar readNumber(const std::string& word, const std::filesystem::path& file, int lineNumber,
                         const std::string& column)
{
    char* end = nullptr;
    const scalar value = std::strtod(word.c_str(), &end);
    if (word.empty() || *end != '\0') {
        throw std::runtime_error(file.string() + ":" + std::to_string(lineNumber) + ": expected a number in column '" +
                                 column + "', found " + (word.empty() ? "the end of the line" : "'" + word + "'"));
    }
    return value;
}

inline void readStatistics(StabilityRun& run)
{
    const auto file = run.root / "postProcessing" / "statistics" / "0" / "solverStatistics.dat";
    std::ifstream in(file);
    std::vector<std::string> names;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream words(line);
        if (line.rfind('#', 0) == 0) {
            words.ignore(1);
            std::vector<std::string> header;
            for (std::string word; words >> word;) {
                header.push_back(word);
            }
            if (header.size() == 2) {
                run.header[header[0]] = readNumber(header[1], file, lineNumber, header[0]);
            } else {
                names = header;
            }
            continue;
        }
        for (const auto& name : names) {
            std::string word;
            words >> word;
            run.columns[name].push_back(readNumber(word, file, lineNumber, name));
        }
    }
}

// runCase OPTIONS CASE <scratch>, with the built tools first on PATH; `label` names the run.
inline StabilityRun runStabilityCase(const std::string& name, const std::vector<std::string>& options,
                                     const std::string& label)
{
    StabilityRun run;
    run.root = std::filesystem::temp_directory_path() /
               ("mps-test-stability-" + std::to_string(::getpid()) + "-" + label);
    const std::string stability = std::string(MPS_SOURCE_DIR) + "/tutorials/stability";
    std::string command = "PATH='" + std::string(MPS_BINARY_DIR) + "':\"$PATH\" '" + stability + "/runCase'";
    for (const auto& option : options) {
        command += " '" + option + "'";
    }
    command += " '" + stability + "/" + name + "' '" + run.root.string() + "' > '" + run.root.string() +
               ".log' 2>&1";
    const int status = std::system(command.c_str());
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (!WIFEXITED(status)) {
        throw std::runtime_error("runCase of " + name + " did not exit (status " + std::to_string(status) +
                                 "); its output: " + run.root.string() + ".log");
    }
    run.log = readText(run.root / "log.mpsSolve");
    if (run.log.empty()) {
        run.log = readText(run.root.string() + ".log");
    }
    try {
        readStatistics(run);
    } catch (const std::runtime_error& error) {
        // A run that failed may have stopped in the middle of a row: say that first.
        if (run.exitCode != 0) {
            throw std::runtime_error("runCase of " + name + " exited with code " + std::to_string(run.exitCode) +
                                     " (" + (run.root / "log.mpsSolve").string() + "); " + error.what());
        }
        throw;
    }
    return run;
}

// Deletes the runs' scratch folders when the test program ends, unless MPS_KEEP_RUNS is set.
struct StabilityRuns {
    std::map<std::string, StabilityRun> byName;
    ~StabilityRuns()
    {
        if (std::getenv("MPS_KEEP_RUNS")) {
            return;
        }
        for (const auto& [name, run] : byName) {
            std::filesystem::remove_all(run.root);
            std::filesystem::remove(run.root.string() + ".log");
        }
    }
};

// The run of `name` with these options, made once per test program: a case's bounds that
// the solver meets and its open targets are separate test cases over the same run. Runs of
// one case and settings with other options get the folder name's label a number.
// `settings` names a set of etc/caseDicts (runCase -settings), "" the case's own.
inline const StabilityRun& stabilityRun(const std::string& name, std::vector<std::string> options,
                                        const std::string& settings = "")
{
    static StabilityRuns runs;
    const std::string label = settings.empty() ? name : name + "-" + settings;
    if (!settings.empty()) {
        options.insert(options.end(), {"-settings", settings});
    }
    std::string key = label;  // one run per case, settings and options: "label option ..."
    for (const auto& option : options) {
        key += " " + option;
    }
    auto found = runs.byName.find(key);
    if (found == runs.byName.end()) {
        const auto sameLabel = std::count_if(runs.byName.begin(), runs.byName.end(), [&](const auto& entry) {
            return entry.first == label || entry.first.rfind(label + " ", 0) == 0;
        });
        const std::string folderLabel = sameLabel == 0 ? label : label + "-" + std::to_string(sameLabel + 1);
        found = runs.byName.emplace(key, runStabilityCase(name, options, folderLabel)).first;
    }
    return found->second;
}

} // namespace mps::test
