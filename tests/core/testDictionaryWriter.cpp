// Writing dictionaries: OpenFOAM layout, and reading back gives the same tree with
// bit-identical scalars.

#include "core/Application.hpp"
#include "core/Dictionary.hpp"

#include "testDictionaryHelpers.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <unistd.h>

using namespace mps;
using mps::test::errorMessage;
namespace fs = std::filesystem;

namespace {

// Same keywords in the same order, same kinds, same token texts, recursively.
void requireSameTree(const Dictionary& a, const Dictionary& b)
{
    INFO("dictionary " << a.name());
    REQUIRE(a.keywords() == b.keywords());
    for (std::size_t i = 0; i < a.entries().size(); ++i) {
        const Entry& x = a.entries()[i];
        const Entry& y = b.entries()[i];
        INFO("keyword " << x.keyword());
        REQUIRE(x.isDict() == y.isDict());
        if (x.isDict()) {
            CHECK(x.dict().name() == y.dict().name());
            requireSameTree(x.dict(), y.dict());
            continue;
        }
        REQUIRE(x.tokens().size() == y.tokens().size());
        for (std::size_t t = 0; t < x.tokens().size(); ++t) {
            CHECK(x.tokens()[t].kind == y.tokens()[t].kind);
            CHECK(x.tokens()[t].text == y.tokens()[t].text);
        }
    }
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct ScratchFolder {
    fs::path path = fs::temp_directory_path() / ("mpsTestDictionaryWriter-" + std::to_string(::getpid()));
    ScratchFolder() { fs::create_directories(path); }
    ~ScratchFolder() { fs::remove_all(path); }
};

} // namespace

TEST_CASE("toString lays entries out as OpenFOAM does", "[dictionary][writer]")
{
    Dictionary dict("controlDict");
    dict.set<std::string>("application", "mpsSolve");
    dict.set<scalar>("deltaT", 0.001);
    dict.set<label>("writeInterval", 100);
    dict.set<bool>("adjustTimeStep", true);
    dict.set<std::string>("averyveryverylongkeyword", "x");
    Dictionary& probes = dict.setDict("functions").setDict("probes1");
    probes.set<std::vector<std::string>>("fields", {"p", "U"});
    probes.set<Vector>("location", Vector(0.5, -0.25, 0));
    dict.set<std::string>("title", "dam break, 2D");

    CHECK(dict.toString()
          == "application     mpsSolve;\n"
             "deltaT          0.001;\n"
             "writeInterval   100;\n"
             "adjustTimeStep  true;\n"
             "averyveryverylongkeyword x;\n"
             "\n"
             "functions\n"
             "{\n"
             "    probes1\n"
             "    {\n"
             "        fields          2(p U);\n"
             "        location        (0.5 -0.25 0);\n"
             "    }\n"
             "}\n"
             "\n"
             "title           \"dam break, 2D\";\n");
    CHECK(probes.name() == "controlDict.functions.probes1");
}

TEST_CASE("Long lists are written one element per line and read back", "[dictionary][writer]")
{
    std::vector<Vector> points;
    for (int i = 0; i < 12; ++i) {
        points.emplace_back(0.125 * i, -0.5 * i, 0);
    }
    Dictionary dict("sampleDict");
    Dictionary& sets = dict.setDict("sets");
    sets.set("points", points);
    const std::string text = dict.toString();
    CHECK_THAT(text, Catch::Contains("    points          12\n    (\n        (0 -0 0)\n        (0.125 -0.5 0)\n"));
    CHECK_THAT(text, Catch::Contains("        (1.375 -5.5 0)\n    );\n"));
    const auto back = Dictionary::parse(text, "system/sampleDict");
    CHECK(back.subDict("sets").get<std::vector<Vector>>("points") == points);
}

TEST_CASE("Building replaces entries in place, removes and reuses sub-dictionaries", "[dictionary][writer]")
{
    Dictionary dict("d");
    dict.set<label>("a", 1);
    dict.set<label>("b", 2);
    dict.set<std::string>("a", "one");
    CHECK(dict.keywords() == std::vector<std::string>{"a", "b"});
    CHECK(dict.get<std::string>("a") == "one");
    dict.setDict("s").set<label>("x", 1);
    dict.setDict("s").set<label>("y", 2);
    CHECK(dict.subDict("s").keywords() == std::vector<std::string>{"x", "y"});
    dict.setDict("b");  // a value replaced by an empty sub-dictionary
    CHECK(dict.isDict("b"));
    CHECK(dict.remove("a"));
    CHECK_FALSE(dict.remove("a"));
    CHECK(dict.keywords() == std::vector<std::string>{"b", "s"});

    Dictionary other("other");
    other.set<scalar>("z", 3);
    dict.add(Entry("moved", other, {}));
    CHECK(dict.subDict("moved").name() == "d.moved");
}

TEST_CASE("Every value type reads back as it was set", "[dictionary][writer]")
{
    Dictionary dict("values");
    dict.set<scalar>("scalar", -1.25e-7);
    dict.set<label>("label", std::numeric_limits<label>::min());
    dict.set<int>("int", std::numeric_limits<int>::max());
    dict.set<bool>("off", false);
    dict.set<Vector>("vector", Vector(1e300, -0.0, 5e-324));
    dict.set<std::vector<label>>("labels", {1, -2, 3});
    dict.set<std::vector<int>>("ints", {});
    dict.set<std::vector<bool>>("switches", {true, false, true});
    const std::vector<std::string> awkward{"plain",  "two words", "", "with \"quotes\"", "back\\slash",
                                           "tab\tnew\nline", "$notMacro", "#notDirective", "12", "-3.5",
                                           "a;b", "{", "x//y", "x/*y"};
    dict.set("strings", awkward);
    for (std::size_t i = 0; i < awkward.size(); ++i) {
        dict.set<std::string>("string" + std::to_string(i), awkward[i]);
    }
    // Keywords that are not plain words are quoted.
    dict.set<label>("0.1", 1);
    dict.set<label>("two words", 2);

    const auto back = Dictionary::parse(dict.toString(), "values");
    requireSameTree(dict, back);
    CHECK(std::bit_cast<std::uint64_t>(back.get<scalar>("scalar")) == std::bit_cast<std::uint64_t>(-1.25e-7));
    CHECK(back.get<label>("label") == std::numeric_limits<label>::min());
    CHECK(back.get<int>("int") == std::numeric_limits<int>::max());
    CHECK_FALSE(back.get<bool>("off"));
    const Vector v = back.get<Vector>("vector");
    CHECK(v.x() == 1e300);
    CHECK(std::signbit(v.y()));
    CHECK(v.z() == 5e-324);
    CHECK(back.get<std::vector<label>>("labels") == std::vector<label>{1, -2, 3});
    CHECK(back.get<std::vector<int>>("ints").empty());
    CHECK(back.get<std::vector<bool>>("switches") == std::vector<bool>{true, false, true});
    CHECK(back.get<std::vector<std::string>>("strings") == awkward);
    for (std::size_t i = 0; i < awkward.size(); ++i) {
        CHECK(back.get<std::string>("string" + std::to_string(i)) == awkward[i]);
    }
    CHECK(back.get<label>("0.1") == 1);
    CHECK(back.get<label>("two words") == 2);
}

TEST_CASE("Scalars round-trip bit-exactly", "[dictionary][writer]")
{
    std::mt19937_64 random(20261213);
    std::vector<scalar> values{0.1, 1.0 / 3.0, -0.0, std::numeric_limits<scalar>::min(),
                               std::numeric_limits<scalar>::denorm_min(), std::numeric_limits<scalar>::max(),
                               std::numeric_limits<scalar>::lowest(), 1e-5, 2.0, 123456789012345678.0};
    while (values.size() < 2000) {
        const scalar value = std::bit_cast<scalar>(random());
        if (std::isfinite(value)) {
            values.push_back(value);
        }
    }
    Dictionary dict("roundTrip");
    dict.set("all", values);
    for (std::size_t i = 0; i < 50; ++i) {
        dict.set("s" + std::to_string(i), values[i]);
    }
    const auto back = Dictionary::parse(dict.toString(), "roundTrip");
    const auto read = back.get<std::vector<scalar>>("all");
    REQUIRE(read.size() == values.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        differing += std::bit_cast<std::uint64_t>(read[i]) != std::bit_cast<std::uint64_t>(values[i]);
    }
    CHECK(differing == 0);
    for (std::size_t i = 0; i < 50; ++i) {
        CHECK(std::bit_cast<std::uint64_t>(back.get<scalar>("s" + std::to_string(i)))
              == std::bit_cast<std::uint64_t>(values[i]));
    }
}

TEST_CASE("Non-finite scalars cannot be written", "[dictionary][writer]")
{
    Dictionary dict("d");
    CHECK(errorMessage([&] { dict.set<scalar>("maxDeltaT", std::numeric_limits<scalar>::infinity()); })
          == "cannot write keyword 'maxDeltaT': the value is not finite");
    CHECK(errorMessage([&] { dict.set<Vector>("g", Vector(0, std::nan(""), 0)); })
          == "cannot write keyword 'g': the value is not finite");
    CHECK(dict.empty());
}

TEST_CASE("writeFile writes banner, header, entries and footer that read back to the same tree",
          "[dictionary][writer]")
{
    ScratchFolder scratch;
    const auto original = Dictionary::readFile(fs::path(MPS_TEST_DATA_DIR) / "dictionaries/case/system/controlDict");
    const fs::path file = scratch.path / "controlDict";
    original.writeFile(file, "dictionary", "controlDict");

    const std::string text = readText(file);
    CHECK_THAT(text, Catch::StartsWith("/*--------------------------------*- C++ -*----------------------------------*\\\n"
                                       "|  mps: Moving Particle Semi-implicit"));
    CHECK_THAT(text, Catch::Contains(std::string("|  Version: ") + version()));
    CHECK_THAT(text, Catch::Contains("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                                     "    class       dictionary;\n    object      controlDict;\n}\n"));
    CHECK_THAT(text, Catch::EndsWith("\n// ************************************************************************* //\n"));
    CHECK_THAT(text, Catch::Contains("\nmaxDeltaT       1e-4;\n"));  // $deltaT's tokens, as read
    // The box is as wide as the separator lines, 79 characters as in OpenFOAM.
    for (const auto& line : {std::string("/*----"), std::string("|  mps"), std::string("|  Version"),
                             std::string("\\*---"), std::string("// * *"), std::string("// ***")}) {
        const auto at = text.find(line);
        REQUIRE(at != std::string::npos);
        CHECK(text.find('\n', at) - at == 79);
    }
    CHECK(fs::directory_iterator(scratch.path)->path() == file);  // no temporary left behind

    const auto back = Dictionary::readFile(file);
    // The header is written afresh (without the original's `location`); the rest is the same tree.
    CHECK(back.subDict("FoamFile").get<std::string>("object") == "controlDict");
    Dictionary withoutHeader = original;
    withoutHeader.remove("FoamFile");
    Dictionary backWithoutHeader = back;
    backWithoutHeader.remove("FoamFile");
    requireSameTree(withoutHeader, backWithoutHeader);
    CHECK(back.subDict("functions").subDict("waterGauge").get<std::vector<Vector>>("probeLocations")
          == original.subDict("functions").subDict("waterGauge").get<std::vector<Vector>>("probeLocations"));
}

TEST_CASE("writeFile reports a folder it cannot write to", "[dictionary][writer]")
{
    Dictionary dict("d");
    CHECK(errorMessage([&] { dict.writeFile("/nonexistent/folder/d", "dictionary", "d"); })
          == "cannot write dictionary file '/nonexistent/folder/d'");
}

TEST_CASE("foamFileHeader takes extra entries for field files", "[dictionary][writer]")
{
    const std::string header = foamFileHeader("binary", "scalarField", "p", "arch \"LSB;label=64;scalar=64\";");
    CHECK_THAT(header, Catch::Contains("    object      p;\n    arch \"LSB;label=64;scalar=64\";\n}\n"));
    CHECK_THAT(header, Catch::EndsWith("// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n"));
    const auto dict = Dictionary::parse(header + "x 1;\n", "0/p");
    const Dictionary& foamFile = dict.subDict("FoamFile");
    CHECK(foamFile.get<std::string>("format") == "binary");
    CHECK(foamFile.get<std::string>("class") == "scalarField");
    CHECK(foamFile.get<std::string>("object") == "p");
    CHECK(foamFile.get<std::string>("arch") == "LSB;label=64;scalar=64");
    CHECK(dict.get<label>("x") == 1);
}
