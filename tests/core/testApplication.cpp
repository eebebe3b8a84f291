// The command-line conventions: option spelling, usage, exit codes and FATAL ERROR output.

#include "core/Application.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <unistd.h>

using namespace mps;
namespace fs = std::filesystem;

namespace {

// Redirects std::cout and std::cerr for the lifetime of the object.
class CapturedOutput {
public:
    CapturedOutput() : out_(std::cout.rdbuf(outText_.rdbuf())), err_(std::cerr.rdbuf(errText_.rdbuf())) {}
    ~CapturedOutput()
    {
        std::cout.rdbuf(out_);
        std::cerr.rdbuf(err_);
    }
    std::string out() const { return outText_.str(); }
    std::string err() const { return errText_.str(); }

private:
    std::ostringstream outText_;
    std::ostringstream errText_;
    std::streambuf* out_;
    std::streambuf* err_;
};

struct RunResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

// Runs `app` on the arguments (the tool name is prepended) with output captured.
RunResult run(Application& app, std::vector<std::string> args, const std::function<void(const Arguments&)>& body)
{
    args.insert(args.begin(), app.tool());
    std::vector<char*> argv;
    for (auto& arg : args) {
        argv.push_back(arg.data());
    }
    argv.push_back(nullptr);
    CapturedOutput captured;
    RunResult result;
    result.exitCode = app.run(static_cast<int>(args.size()), argv.data(), body);
    result.out = captured.out();
    result.err = captured.err();
    return result;
}

// A case folder of its own for each test, removed afterwards.
struct ScratchCase {
    fs::path root = fs::temp_directory_path() / ("mpsTestApplication-" + std::to_string(::getpid()));
    ScratchCase() { fs::create_directories(root / "system"); }
    ~ScratchCase() { fs::remove_all(root); }
};

Application postProcessor()
{
    Application app("mpsTestTool", "Tests the command-line conventions");
    app.addTimeSelection();
    app.options().add_options()("scale", boost::program_options::value<double>(), "a scale factor")(
        "ascii", "write ASCII");
    return app;
}

} // namespace

TEST_CASE("Single-dash and double-dash options parse alike", "[application]")
{
    ScratchCase scratch;
    for (const std::string dash : {"-", "--"}) {
        Application app = postProcessor();
        TimeSelectionOptions times;
        double scale = 0;
        bool ascii = false;
        fs::path root;
        const auto result = run(app,
                                {dash + "case", scratch.root.string(), dash + "time", "0.1,0.2:0.5", dash + "latestTime",
                                 dash + "noZero", dash + "scale", "-1.5", dash + "ascii"},
                                [&](const Arguments& args) {
                                    times = args.times();
                                    scale = args.get<double>("scale");
                                    ascii = args.has("ascii");
                                    root = args.simulationCase().root();
                                });
        INFO("dash: " << dash << "\nstderr: " << result.err);
        CHECK(result.exitCode == 0);
        CHECK(result.err.empty());
        CHECK(times.time == "0.1,0.2:0.5");
        CHECK(times.latestTime);
        CHECK(times.noZero);
        CHECK(scale == -1.5);  // a negative number stays a value
        CHECK(ascii);
        CHECK(root == scratch.root);
    }
}

TEST_CASE("The banner names tool, version, case, host and PID", "[application]")
{
    ScratchCase scratch;
    Application app = postProcessor();
    const auto result = run(app, {"-case", scratch.root.string()}, [](const Arguments&) { logInfo("working"); });
    CHECK(result.exitCode == 0);
    CHECK_THAT(result.out, Catch::Contains("mps: Moving Particle Semi-implicit"));
    CHECK_THAT(result.out, Catch::Contains(std::string("Version: ") + version()));
    CHECK_THAT(result.out, Catch::Contains("Exec   : mpsTestTool -case " + scratch.root.string()));
    CHECK_THAT(result.out, Catch::Contains("Case   : " + scratch.root.string()));
    CHECK_THAT(result.out, Catch::Contains("PID    : " + std::to_string(::getpid())));
    CHECK_THAT(result.out, Catch::Contains("Host   : "));
    CHECK_THAT(result.out, Catch::EndsWith("working\nEnd\n"));
}

TEST_CASE("Without -case the current directory is the case", "[application]")
{
    Application app = postProcessor();
    fs::path root;
    const auto result = run(app, {}, [&](const Arguments& args) { root = args.simulationCase().root(); });
    CHECK(result.exitCode == 0);
    CHECK(root == fs::path("."));
}

TEST_CASE("-help prints the usage and exits with 0; -version prints the version", "[application]")
{
    Application app = postProcessor();
    bool ran = false;
    const auto help = run(app, {"-help"}, [&](const Arguments&) { ran = true; });
    CHECK(help.exitCode == 0);
    CHECK_FALSE(ran);
    CHECK_THAT(help.out, Catch::StartsWith("Usage: mpsTestTool [OPTIONS]\n\nTests the command-line conventions\n"));
    CHECK_THAT(help.out, Catch::Contains("  -case arg (=.)"));
    CHECK_THAT(help.out, Catch::Contains("  -latestTime"));
    CHECK_THAT(help.out, Catch::Contains("  -scale arg"));

    const auto versionRun = run(app, {"--version"}, [&](const Arguments&) { ran = true; });
    CHECK(versionRun.exitCode == 0);
    CHECK_FALSE(ran);
    CHECK(versionRun.out == std::string("mpsTestTool ") + version() + "\n");
}

TEST_CASE("An unknown option prints the message and the usage to stderr and exits with 1", "[application]")
{
    Application app = postProcessor();
    bool ran = false;
    const auto result = run(app, {"-lastTime"}, [&](const Arguments&) { ran = true; });
    CHECK(result.exitCode == 1);
    CHECK_FALSE(ran);
    CHECK_THAT(result.err, Catch::StartsWith("mpsTestTool: unknown option '-lastTime'\n\nUsage: mpsTestTool"));
    CHECK_THAT(result.err, Catch::Contains("  -latestTime"));

    // No abbreviations: OpenFOAM has none, and they would change meaning as options are added.
    const auto abbreviated = run(app, {"-latest"}, [&](const Arguments&) { ran = true; });
    CHECK(abbreviated.exitCode == 1);
    CHECK_THAT(abbreviated.err, Catch::StartsWith("mpsTestTool: unknown option '-latest'"));

    const auto missingValue = run(app, {"-case"}, [&](const Arguments&) { ran = true; });
    CHECK(missingValue.exitCode == 1);
    CHECK_THAT(missingValue.err, Catch::StartsWith("mpsTestTool: the required argument for option '-case' is missing"));
    CHECK_FALSE(ran);
}

TEST_CASE("An Error escaping the body is printed once as FATAL ERROR with its file and line", "[application]")
{
    ScratchCase scratch;
    Application app = postProcessor();
    const auto positioned = run(app, {"-case", scratch.root.string()}, [](const Arguments&) {
        throw Error("keyword 'deltaT' is undefined", SourcePosition{"system/controlDict", 12});
    });
    CHECK(positioned.exitCode == 1);
    CHECK(positioned.err
          == "\n--> FATAL ERROR: keyword 'deltaT' is undefined\n    file: system/controlDict at line 12.\n");

    const auto wholeFile = run(app, {"-case", scratch.root.string()},
                               [](const Arguments&) { throw Error("truncated", SourcePosition{"0/p", 0}); });
    CHECK(wholeFile.err == "\n--> FATAL ERROR: truncated\n    file: 0/p.\n");

    const auto unpositioned = run(app, {"-case", scratch.root.string()},
                                  [](const Arguments&) { throw std::runtime_error("out of memory"); });
    CHECK(unpositioned.exitCode == 1);
    CHECK(unpositioned.err == "\n--> FATAL ERROR: out of memory\n");
}

TEST_CASE("Asking for an option that was not given is a FATAL ERROR naming it", "[application]")
{
    ScratchCase scratch;
    Application app = postProcessor();
    const auto result = run(app, {"-case", scratch.root.string()}, [](const Arguments& args) { args.get<double>("scale"); });
    CHECK(result.exitCode == 1);
    CHECK(result.err == "\n--> FATAL ERROR: option -scale is required but was not given\n");
}

TEST_CASE("A missing case directory is a FATAL ERROR, not a crash", "[application]")
{
    Application app = postProcessor();
    bool ran = false;
    const auto result = run(app, {"-case", "/nonexistent/mpsCase"}, [&](const Arguments&) { ran = true; });
    CHECK(result.exitCode == 1);
    CHECK_FALSE(ran);
    CHECK_THAT(result.err, Catch::StartsWith("\n--> FATAL ERROR: ") && Catch::Contains("/nonexistent/mpsCase"));
}

TEST_CASE("Tools without a case have no -case option", "[application]")
{
    Application app("mpsNoCase", "Needs no case");
    app.withoutCase();
    const auto result = run(app, {"-case", "x"}, [](const Arguments&) {});
    CHECK(result.exitCode == 1);
    CHECK_THAT(result.err, Catch::StartsWith("mpsNoCase: unknown option '-case'"));

    std::string message;
    const auto noCase = run(app, {}, [&](const Arguments& args) { args.simulationCase(); });
    CHECK(noCase.exitCode == 1);
    CHECK(noCase.err == "\n--> FATAL ERROR: this tool does not work on a case (it has no -case option)\n");
}

TEST_CASE("Warnings read alike in every tool", "[application]")
{
    CapturedOutput captured;
    logWarning("writeInterval is not a multiple of deltaT", SourcePosition{"system/controlDict", 4});
    logWarning("no particles");
    CHECK(captured.out()
          == "--> WARNING: system/controlDict:4: writeInterval is not a multiple of deltaT\n--> WARNING: no particles\n");
}
