#include "core/Application.hpp"

#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace mps {

// project(VERSION) of the top-level CMakeLists.txt, passed in by libs/core/CMakeLists.txt.
const char* version()
{
    return MPS_VERSION;
}

void logInfo(const std::string& line)
{
    std::cout << line << '\n';
}

void logWarning(const std::string& line, const SourcePosition& where)
{
    const std::string position = where.str();
    std::cout << "--> WARNING: " << (position.empty() ? "" : position + ": ") << line << std::endl;
}

Arguments::Arguments(po::variables_map values, std::optional<Case> simulationCase, TimeSelectionOptions times)
    : values_(std::move(values)), case_(std::move(simulationCase)), times_(std::move(times))
{
}

const Case& Arguments::simulationCase() const
{
    if (!case_) {
        throw Error("this tool does not work on a case (it has no -case option)");
    }
    return *case_;
}

Application::Application(std::string tool, std::string description)
    : tool_(std::move(tool)), description_(std::move(description)), options_("Options")
{
}

void Application::addTimeSelection()
{
    timeSelection_ = true;
}

namespace {

// OpenFOAM spells long options with one dash; Boost wants two. A lone dash followed by a
// digit or a point is a negative number, a value, and stays as it is.
std::vector<std::string> doubleDashed(int argc, char* argv[])
{
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool singleDash = arg.size() > 1 && arg[0] == '-' && arg[1] != '-';
        const bool negativeNumber = singleDash && (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
        if (singleDash && !negativeNumber) {
            std::string dashed = "--";
            dashed.append(arg, 1);
            args.push_back(std::move(dashed));
        } else {
            args.push_back(arg);
        }
    }
    return args;
}

// The option name as the user typed it, for messages: "--lastTime" given as "-lastTime".
std::string asTyped(const std::string& option, int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i) {
        if (option == argv[i] || option == std::string("-") + argv[i]) {
            return argv[i];
        }
    }
    return option;
}

// Boost prints `--name`; the suite documents OpenFOAM's `-name`.
std::string singleDashed(std::string text)
{
    for (std::size_t at = text.find("  --"); at != std::string::npos; at = text.find("  --", at + 3)) {
        text.erase(at + 2, 1);
    }
    return text;
}

std::string now(const char* format)
{
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm local{};
    localtime_r(&t, &local);
    char buffer[64];
    std::strftime(buffer, sizeof buffer, format, &local);
    return buffer;
}

std::string hostName()
{
    char buffer[256] = {};
    if (gethostname(buffer, sizeof buffer - 1) != 0) {
        return "unknown";
    }
    return buffer;
}

void printBanner(const std::string& tool, int argc, char* argv[], const std::string& casePath)
{
    std::string exec = tool;
    for (int i = 1; i < argc; ++i) {
        exec += ' ';
        exec += argv[i];
    }
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
              << "  mps: Moving Particle Semi-implicit                   Version: " << version() << '\n'
              << "\\*---------------------------------------------------------------------------*/\n"
              << "Exec   : " << exec << '\n'
              << "Date   : " << now("%b %d %Y") << '\n'
              << "Time   : " << now("%H:%M:%S") << '\n'
              << "Host   : " << hostName() << '\n'
              << "PID    : " << ::getpid() << '\n';
    if (!casePath.empty()) {
        std::cout << "Case   : " << casePath << '\n';
    }
    std::cout << "\n" << std::flush;
}

void printFatalError(const std::string& message, const SourcePosition& where)
{
    std::cout << std::flush;
    // Composed first and written in one piece: std::cerr writes every insertion at once, and
    // in a parallel run every process reports the same bad input, so a message written in
    // pieces interleaves line by line with the other processes' copies.
    std::string text = "\n--> FATAL ERROR: " + message + '\n';
    if (!where.file.empty()) {
        text += "    file: " + where.file;
        if (where.line > 0) {
            text += " at line " + std::to_string(where.line);
        }
        text += ".\n";
    }
    std::cerr << text << std::flush;
}

} // namespace

int Application::run(int argc, char* argv[], const std::function<void(const Arguments&)>& body)
{
    po::options_description general("General options");
    if (needsCase_) {
        general.add_options()("case", po::value<std::string>()->default_value("."), "the case directory");
    }
    general.add_options()("help", "print this usage and exit")("version", "print the version and exit");
    po::options_description times("Time selection");
    times.add_options()
        ("time", po::value<std::string>(), "times to process: comma-separated times and ranges, e.g. '0.1,0.2:0.5'")
        ("latestTime", "process only the latest time")
        ("noZero", "leave out the 0 folder unless selected explicitly");

    po::options_description all;
    std::ostringstream usageText;
    usageText << "Usage: " << tool_ << " [OPTIONS]\n\n" << description_ << "\n\n";
    for (const auto* group : {&general, &times, &options_}) {
        if ((group != &times || timeSelection_) && !group->options().empty()) {
            all.add(*group);
            usageText << *group << '\n';
        }
    }
    usageText << "Options are spelt with one dash as in OpenFOAM (-case); two dashes work too.\n";
    const std::string usage = singleDashed(usageText.str());

    po::variables_map values;
    try {
        const auto style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
        po::store(po::command_line_parser(doubleDashed(argc, argv)).options(all).style(style).run(), values);
        po::notify(values);
    } catch (const po::unknown_option& e) {
        std::cerr << tool_ << ": unknown option '" << asTyped(e.get_option_name(), argc, argv) << "'\n\n" << usage;
        return 1;
    } catch (const po::error& e) {
        std::string message = e.what();
        for (std::size_t at = message.find("'--"); at != std::string::npos; at = message.find("'--", at + 2)) {
            message.erase(at + 1, 1);
        }
        std::cerr << tool_ << ": " << message << "\n\n" << usage;
        return 1;
    }

    if (values.count("help")) {
        std::cout << usage;
        return 0;
    }
    if (values.count("version")) {
        std::cout << tool_ << " " << version() << '\n';
        return 0;
    }

    const bool parallel = parallel_ && values.count("parallel") > 0;
    try {
        if (parallel && !parallel_->start()) {
            std::cout.rdbuf(nullptr);
        }
        std::string casePath;
        if (needsCase_) {
            casePath = fs::absolute(values["case"].as<std::string>()).lexically_normal().string();
        }
        printBanner(tool_, argc, argv, casePath);
        std::optional<Case> simulationCase;
        if (needsCase_) {
            simulationCase.emplace(values["case"].as<std::string>());
        }
        TimeSelectionOptions times;
        if (timeSelection_) {
            times.time = values.count("time") ? values["time"].as<std::string>() : std::string();
            times.latestTime = values.count("latestTime") > 0;
            times.noZero = values.count("noZero") > 0;
        }
        body(Arguments(values, std::move(simulationCase), times));
        std::cout << "End\n" << std::flush;
        return 0;
    } catch (const Error& e) {
        printFatalError(e.message(), e.where());
    } catch (const std::exception& e) {
        printFatalError(e.what(), {});
    }
    if (parallel) {
        std::cerr << std::flush;
        parallel_->abort();
    }
    return 1;
}

void Application::addParallelOption(ParallelStart parallel)
{
    options_.add_options()("parallel", "run on the processes mpirun starts, each on its subdomain "
                                       "(system/decomposeParDict)");
    parallel_ = std::move(parallel);
}

} // namespace mps
