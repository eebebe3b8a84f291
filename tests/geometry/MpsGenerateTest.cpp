// mpsGenerate run as a user runs it: on a case directory, reading system/generateDict,
// writing 0/ and constant/lattice, or reporting bad input and writing nothing.

#include "GenerateHelpers.hpp"
#include "StlFiles.hpp"
#include "core/CaseLattice.hpp"
#include "core/Case.hpp"
#include "core/TimeFolder.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace mps;
using namespace mps::test;
namespace fs = std::filesystem;

namespace {

const fs::path dataDir = MPS_TEST_DATA_DIR "/geometry";
const fs::path scratch = fs::temp_directory_path() / ("mpsGenerateTest-" + std::to_string(getpid()));

// Removes the test cases when the test program ends.
struct ScratchCleaner {
    ~ScratchCleaner() { fs::remove_all(scratch); }
} scratchCleaner;

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A fresh case folder with system/generateDict copied from `generateDict`.
fs::path makeCase(const std::string& name, const fs::path& generateDict)
{
    const fs::path root = scratch / name;
    fs::remove_all(root);
    fs::create_directories(root / "system");
    fs::copy_file(generateDict, root / "system/generateDict");
    return root;
}

struct Run {
    int exitCode = -1;
    std::string log;
};

Run runGenerate(const fs::path& root)
{
    const std::string command = std::string(MPS_BINARY_DIR) + "/mpsGenerate -case '" + root.string() + "' > '" +
                                (root / "log.mpsGenerate").string() + "' 2>&1";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(root / "log.mpsGenerate")};
}

// Every file below `folder` (relative path -> content), to prove a run changed nothing.
std::map<std::string, std::string> snapshot(const fs::path& folder)
{
    std::map<std::string, std::string> files;
    if (!fs::exists(folder)) {
        return files;
    }
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        files[fs::relative(entry.path(), folder).string()] = entry.is_regular_file() ? readText(entry.path()) : "<dir>";
    }
    return files;
}

} // namespace

TEST_CASE("mpsGenerate writes the dam break's 0/ and constant/lattice", "[geometry][mpsGenerate]")
{
    const fs::path root = makeCase("damBreak", MPS_TEST_DATA_DIR "/../../tutorials/damBreak/system/generateDict");
    const Run run = runGenerate(root);
    INFO(run.log);
    REQUIRE(run.exitCode == 0);

    const Case simulationCase(root);
    const ParticleFields fields = readTimeFolder(simulationCase, "0");
    const double l0 = 0.005;
    const auto& type = fields.type();
    const auto fluid = std::count(type.begin(), type.end(), static_cast<label>(ParticleType::fluid));
    CHECK(fluid == 7200);
    CHECK(run.log.find("fluid 7200") != std::string::npos);
    // Positions went through ascii at precision 10 (no controlDict): still a lattice.
    CHECK(minimumPairDistance(fields.position()) >= 0.999 * l0);
    REQUIRE(fields.has("shape"));
    const auto& shape = fields.get<label>("shape");
    for (std::size_t i = 0; i < fields.size(); ++i) {
        CHECK(shape[i] == (type[i] == static_cast<label>(ParticleType::fluid) ? 1 : 0));
        CHECK(fields.p()[i] == 0);
        CHECK(fields.U()[i] == Vector::Zero());
    }

    const CaseLattice lattice = CaseLattice::read(Case(root));
    CHECK(lattice.dimension == 2);
    CHECK(lattice.l0 == l0);
    CHECK(lattice.origin == Vector::Zero());  // the tank's inner corner, the first shape's lower corner
    CHECK(lattice.shapes == std::vector<std::string>{"tank", "column"});
    Vector low = fields.position().front();
    Vector high = low;
    for (const auto& point : fields.position()) {
        low = low.cwiseMin(point);
        high = high.cwiseMax(point);
    }
    CHECK((lattice.bounds.min - low).norm() < 1e-9);
    CHECK((lattice.bounds.max - high).norm() < 1e-9);
}

TEST_CASE("mpsGenerate follows the controlDict's writeFormat", "[geometry][mpsGenerate]")
{
    const fs::path root = makeCase("binary", dataDir / "small.generateDict");
    fs::copy_file(dataDir / "controlDict.binary", root / "system/controlDict");
    const Run run = runGenerate(root);
    INFO(run.log);
    REQUIRE(run.exitCode == 0);
    CHECK(readText(root / "0/position").find("binary") != std::string::npos);

    // Binary keeps every bit: the positions are the generator's own.
    const auto expected = ParticleGenerator(Dictionary::readFile(dataDir / "small.generateDict")).generate();
    const ParticleFields fields = readTimeFolder(Case(root), "0");
    REQUIRE(fields.size() == expected.fields.size());
    CHECK(fields.position() == expected.fields.position());
    CHECK(fields.type() == expected.fields.type());
}

TEST_CASE("bad generateDicts: error with file and line, exit code 1, nothing written", "[geometry][mpsGenerate]")
{
    for (const auto& entry : fs::directory_iterator(dataDir / "bad")) {
        const fs::path bad = entry.path();
        // First line: "// expect line N: <text>".
        std::ifstream in(bad);
        std::string first;
        std::getline(in, first);
        const std::string prefix = "// expect line ";
        REQUIRE(first.rfind(prefix, 0) == 0);
        const std::size_t colon = first.find(": ", prefix.size());
        const std::string line = first.substr(prefix.size(), colon - prefix.size());
        const std::string message = first.substr(colon + 2);
        INFO(bad.filename().string() << " expects line " << line << ": " << message);

        SECTION(bad.stem().string() + " over a previous valid case")
        {
            const fs::path root = makeCase(bad.stem().string(), dataDir / "small.generateDict");
            REQUIRE(runGenerate(root).exitCode == 0);
            const auto zeroBefore = snapshot(root / "0");
            const auto constantBefore = snapshot(root / "constant");
            REQUIRE(zeroBefore.count("position") == 1);

            fs::copy_file(bad, root / "system/generateDict", fs::copy_options::overwrite_existing);
            const Run run = runGenerate(root);
            INFO(run.log);
            CHECK(run.exitCode == 1);
            CHECK(run.log.find("FATAL ERROR") != std::string::npos);
            CHECK(run.log.find("system/generateDict at line " + line + ".") != std::string::npos);
            CHECK(run.log.find(message) != std::string::npos);
            CHECK(snapshot(root / "0") == zeroBefore);
            CHECK(snapshot(root / "constant") == constantBefore);
        }
        SECTION(bad.stem().string() + " in a fresh case")
        {
            const fs::path root = makeCase(bad.stem().string() + "-fresh", bad);
            const Run run = runGenerate(root);
            INFO(run.log);
            CHECK(run.exitCode == 1);
            CHECK_FALSE(fs::exists(root / "0"));
            CHECK_FALSE(fs::exists(root / "constant"));
        }
    }
}

namespace {

// A 3D case: a closed tank, water in its lower half, and an icosphere of constant/geometry
// (1280 facets, binary) in the water. The obstacle's `file` is on line 8.
fs::path makeStlCase(const std::string& name)
{
    const fs::path root = scratch / name;
    fs::remove_all(root);
    fs::create_directories(root / "system");
    std::ofstream(root / "system/generateDict")
        << "l0 0.02;\n"
           "dimension 3;\n"
           "shapes\n"
           "{\n"
           "    tank { type tank; role wall; min (0 0 0); max (0.4 0.4 0.4); layers 2; top closed; }\n"
           "    water { type box; role fluid; min (0 0 0); max (0.4 0.2 0.4); }\n"
           "    ball { type stl; role wall; fill no; layers 2;\n"
           "           file \"constant/geometry/ball.stl\"; scale 0.001; }\n"
           "}\n";
    writeBinaryStl(root / "constant/geometry/ball.stl", icosphereFacets(Vector(200, 150, 200), 80, 3));
    return root;
}

} // namespace

TEST_CASE("mpsGenerate fills an STL surface of constant/geometry", "[geometry][mpsGenerate][stl]")
{
    const fs::path root = makeStlCase("stl");
    const Run run = runGenerate(root);
    INFO(run.log);
    REQUIRE(run.exitCode == 0);

    const auto expected = ParticleGenerator(Dictionary::readFile(root / "system/generateDict")).generate();
    REQUIRE(expected.shapes.size() == 3);
    CHECK(expected.shapes[2].kept[1] > 0);  // the ball's wall layer
    CHECK(expected.shapes[2].kept[2] > 0);  // and its dummy layer
    const ParticleFields fields = readTimeFolder(Case(root), "0");
    REQUIRE(fields.size() == expected.fields.size());
    CHECK(fields.type() == expected.fields.type());
    CHECK(fields.get<label>("shape") == expected.fields.get<label>("shape"));
    CHECK(run.log.find("ball        stl") != std::string::npos);
}

TEST_CASE("a bad STL file: error with the file, exit code 1, nothing written", "[geometry][mpsGenerate][stl]")
{
    const fs::path root = makeStlCase("badStl");
    REQUIRE(runGenerate(root).exitCode == 0);
    const auto zeroBefore = snapshot(root / "0");
    const auto latticeBefore = readText(root / "constant/lattice");
    const fs::path file = root / "constant/geometry/ball.stl";

    std::string message;
    SECTION("open")
    {
        const auto cube = cubeFacets(Vector::Constant(100), Vector::Constant(200));
        writeBinaryStl(file, {cube.begin() + 1, cube.end()});
        message = "STL file '" + file.string() + "' is not closed: 3 edges belong to one triangle only";
    }
    SECTION("truncated")
    {
        fs::resize_file(file, fs::file_size(file) - 1);
        message = "STL file '" + file.string() + "' is neither a binary STL file";
    }
    const Run run = runGenerate(root);
    INFO(run.log);
    CHECK(run.exitCode == 1);
    CHECK(run.log.find("FATAL ERROR") != std::string::npos);
    CHECK(run.log.find(message) != std::string::npos);
    CHECK(run.log.find("system/generateDict at line 8.") != std::string::npos);
    CHECK(run.log.find("vtk") == std::string::npos);  // VTK's output window kept quiet
    CHECK(snapshot(root / "0") == zeroBefore);
    CHECK(readText(root / "constant/lattice") == latticeBefore);
}
