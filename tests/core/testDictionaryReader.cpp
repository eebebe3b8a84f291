// Reading realistic dictionaries: includes, macros, sub-dictionaries and typed values.

#include "core/Dictionary.hpp"
#include "core/FieldFile.hpp"

#include "testDictionaryHelpers.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace mps;
using mps::test::errorMessage;

namespace {

const std::filesystem::path caseDir = std::filesystem::path(MPS_TEST_DATA_DIR) / "dictionaries" / "case";

} // namespace

TEST_CASE("A full controlDict reads with its include, macros and function objects", "[dictionary]")
{
    const auto dict = Dictionary::readFile(caseDir / "system" / "controlDict");

    CHECK(dict.name() == "controlDict");
    REQUIRE(dict.isDict("FoamFile"));
    CHECK(dict.subDict("FoamFile").get<std::string>("location") == "system");
    CHECK(dict.subDict("FoamFile").get<scalar>("version") == 2.0);

    CHECK(dict.get<std::string>("application") == "mpsSolve");
    // From the included file, in the place of the #include.
    CHECK(dict.get<std::string>("startFrom") == "startTime");
    CHECK(dict.get<scalar>("startTime") == 0.0);
    CHECK(dict.get<scalar>("endTime") == 2.0);
    CHECK(dict.get<scalar>("deltaT") == 1e-4);
    const auto keywords = dict.keywords();
    CHECK(keywords[1] == "application");
    CHECK(keywords[2] == "startFrom");

    CHECK(dict.get<std::string>("writeControl") == "adjustableRunTime");
    CHECK(dict.get<scalar>("writeInterval") == 0.05);
    CHECK(dict.get<label>("purgeWrite") == 0);
    CHECK(writeFormats().select(dict, "writeFormat") == WriteFormat::binary);
    CHECK(dict.get<int>("writePrecision") == 8);
    CHECK(dict.get<bool>("adjustTimeStep"));
    CHECK(dict.get<scalar>("maxCo") == 0.2);
    CHECK(dict.get<scalar>("maxDeltaT") == 1e-4);  // $deltaT

    const Dictionary& functions = dict.subDict("functions");
    CHECK(functions.name() == "controlDict.functions");
    CHECK(functions.keywords() == std::vector<std::string>{"probes1", "waterGauge"});

    const Dictionary& probes = functions.subDict("probes1");
    CHECK(probes.name() == "controlDict.functions.probes1");
    CHECK(probes.get<std::string>("type") == "probes");
    CHECK(probes.get<std::vector<std::string>>("fields") == std::vector<std::string>{"p", "U"});
    CHECK(probes.get<scalar>("writeInterval") == 0.05);  // $:writeInterval
    const auto locations = probes.get<std::vector<Vector>>("probeLocations");
    REQUIRE(locations.size() == 2);
    CHECK(locations[0] == Vector(0.1, 0, 0));
    CHECK(locations[1] == Vector(0.2, -0.05, 0));

    // $probes1 merged first, then overridden key by key.
    const Dictionary& gauge = functions.subDict("waterGauge");
    CHECK(gauge.name() == "controlDict.functions.waterGauge");
    CHECK(gauge.get<std::string>("type") == "waveGauge");
    CHECK(gauge.get<std::vector<std::string>>("fields") == std::vector<std::string>{"alpha"});
    CHECK(gauge.get<Vector>("location") == Vector(1.61, 0, 0));
    CHECK(gauge.get<std::vector<Vector>>("probeLocations") == locations);
    CHECK_FALSE(gauge.get<bool>("enabled"));
    CHECK(gauge.keywords()
          == std::vector<std::string>{"type", "fields", "writeInterval", "probeLocations", "location", "enabled"});
}

TEST_CASE("Scalars, labels and switches in every spelling", "[dictionary]")
{
    const auto dict = Dictionary::parse(R"(
        a 1e-5; b -.5; c 2.; d +3; e 1E+3; f -7; g 9223372036854775807;
        on1 on; off1 off; yes1 yes; no1 no; true1 true; false1 false;
        word1 linear<scalar>; word2 p_rgh.orig; word3 a,b:c;
        quoted "a \"b\" \\ c\td";
    )", "system/values");
    CHECK(dict.get<scalar>("a") == 1e-5);
    CHECK(dict.get<scalar>("b") == -0.5);
    CHECK(dict.get<scalar>("c") == 2.0);
    CHECK(dict.get<scalar>("d") == 3.0);
    CHECK(dict.get<scalar>("e") == 1000.0);
    CHECK(dict.get<label>("f") == -7);
    CHECK(dict.get<int>("f") == -7);
    CHECK(dict.get<scalar>("f") == -7.0);
    CHECK(dict.get<label>("g") == std::numeric_limits<label>::max());
    CHECK(dict.get<bool>("on1"));
    CHECK_FALSE(dict.get<bool>("off1"));
    CHECK(dict.get<bool>("yes1"));
    CHECK_FALSE(dict.get<bool>("no1"));
    CHECK(dict.get<bool>("true1"));
    CHECK_FALSE(dict.get<bool>("false1"));
    CHECK(dict.get<std::string>("word1") == "linear<scalar>");
    CHECK(dict.get<std::string>("word2") == "p_rgh.orig");
    CHECK(dict.get<std::string>("word3") == "a,b:c");
    CHECK(dict.get<std::string>("quoted") == "a \"b\" \\ c\td");
}

TEST_CASE("Lists plain, counted and nested", "[dictionary]")
{
    const auto dict = Dictionary::parse(R"(
        plain (1 2 3.5);
        counted 3(4 5 6);
        spaced 2
        (
            yes
            off
        );
        empty ();
        emptyCounted 0();
        vectors 2((1 2 3) (4 5 6));
        words (a "b c" d);
        nested ((1 2) (3 (4 5)));
    )", "system/lists");
    CHECK(dict.get<std::vector<scalar>>("plain") == std::vector<scalar>{1, 2, 3.5});
    CHECK(dict.get<std::vector<label>>("counted") == std::vector<label>{4, 5, 6});
    CHECK(dict.get<std::vector<int>>("counted") == std::vector<int>{4, 5, 6});
    CHECK(dict.get<std::vector<bool>>("spaced") == std::vector<bool>{true, false});
    CHECK(dict.get<std::vector<scalar>>("empty").empty());
    CHECK(dict.get<std::vector<Vector>>("emptyCounted").empty());
    CHECK(dict.get<std::vector<Vector>>("vectors") == std::vector<Vector>{Vector(1, 2, 3), Vector(4, 5, 6)});
    CHECK(dict.get<std::vector<std::string>>("words") == std::vector<std::string>{"a", "b c", "d"});
    // Nested lists are kept as tokens; brackets balance.
    CHECK(dict.entry("nested").tokens().size() == 13);
}

TEST_CASE("Defaults apply only to missing keywords", "[dictionary]")
{
    const auto dict = Dictionary::parse("present 4;\nbad abc;\n", "system/defaults");
    CHECK(dict.getOrDefault<label>("present", 7) == 4);
    CHECK(dict.getOrDefault<label>("absent", 7) == 7);
    CHECK(dict.getOrDefault<std::string>("absent", "x") == "x");
    CHECK(dict.getOrDefault<Vector>("absent", Vector(1, 2, 3)) == Vector(1, 2, 3));
    CHECK(errorMessage([&] { dict.getOrDefault<scalar>("bad", 1.0); })
          == "system/defaults:2: keyword 'bad' in dictionary 'defaults': expected a scalar, found word 'abc'");
}

TEST_CASE("Later keywords override earlier ones; sub-dictionaries merge", "[dictionary]")
{
    const auto dict = Dictionary::parse(R"(
        a 1;
        sub { x 1; y 2; }
        b 2;
        a 3;
        sub { y 5; z 6; }
    )", "system/override");
    CHECK(dict.keywords() == std::vector<std::string>{"a", "sub", "b"});
    CHECK(dict.get<label>("a") == 3);
    CHECK(dict.entry("a").where().line == 5);
    const Dictionary& sub = dict.subDict("sub");
    CHECK(sub.keywords() == std::vector<std::string>{"x", "y", "z"});
    CHECK(sub.get<label>("x") == 1);
    CHECK(sub.get<label>("y") == 5);
    CHECK(sub.get<label>("z") == 6);
}

TEST_CASE("Macros look up outwards, descend with dots and start at the top with a colon", "[dictionary]")
{
    const auto dict = Dictionary::parse(R"(
        rho 1000;
        g (0 -9.81 0);
        fluid { rho 998; nu 1e-6; inner { mu $rho; } }
        a $rho;
        b $fluid.rho;
        c { rho 5; d $:rho; e $rho; f $fluid.inner.mu; }
        list ($rho $fluid.nu 3);
        copy $fluid;
        gravity $g;
        quoted "$rho";
    )", "constant/transportProperties");
    CHECK(dict.get<scalar>("a") == 1000);
    CHECK(dict.get<scalar>("b") == 998);
    CHECK(dict.subDict("fluid").subDict("inner").get<scalar>("mu") == 998);
    CHECK(dict.subDict("c").get<scalar>("d") == 1000);
    CHECK(dict.subDict("c").get<scalar>("e") == 5);
    CHECK(dict.subDict("c").get<scalar>("f") == 998);
    CHECK(dict.get<std::vector<scalar>>("list") == std::vector<scalar>{1000, 1e-6, 3});
    CHECK(dict.get<Vector>("gravity") == Vector(0, -9.81, 0));
    CHECK(dict.get<std::string>("quoted") == "$rho");
    const Dictionary& copy = dict.subDict("copy");
    CHECK(copy.name() == "transportProperties.copy");
    CHECK(copy.get<scalar>("nu") == 1e-6);
    CHECK(copy.subDict("inner").name() == "transportProperties.copy.inner");
    // Spliced tokens report the line of the macro.
    CHECK(dict.entry("a").tokens().at(0).where.line == 5);
}

TEST_CASE("Dimension sets tokenise so that files such as constant/g read", "[dictionary]")
{
    const auto dict = Dictionary::parse(R"(
FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }
dimensions      [0 1 -2 0 0 0 0];
value           (0 -9.81 0);
)", "constant/g");
    CHECK(dict.get<Vector>("value") == Vector(0, -9.81, 0));
    CHECK(dict.entry("dimensions").tokens().size() == 9);
}

TEST_CASE("Entries, keywords and sub-dictionaries are found by name", "[dictionary]")
{
    const auto dict = Dictionary::parse("a 1;\ns { b 2; }\n", "system/find");
    CHECK(dict.found("a"));
    CHECK_FALSE(dict.found("b"));
    CHECK(dict.isDict("s"));
    CHECK_FALSE(dict.isDict("a"));
    CHECK(dict.findDict("missing") == nullptr);
    REQUIRE(dict.findDict("s") != nullptr);
    CHECK(dict.findDict("s")->get<label>("b") == 2);
    CHECK(dict.findEntry("a")->where().str() == "system/find:1");
    CHECK(dict.subDict("s").where().str() == "system/find:2");
}

TEST_CASE("#includeEtc reads the suite's etc folder; later entries override it", "[dictionary]")
{
    // The paper's schemes as a case includes them, with one coefficient changed after.
    const auto dict = Dictionary::parse("#includeEtc \"caseDicts/paper/mpsSchemes\"\n"
                                        "pressureEquation { relaxation 0.2; }\n",
                                        "system/mpsSchemes");
    CHECK(dict.get<std::string>("wallBoundary") == "neumann");
    CHECK_FALSE(dict.get<bool>("gradientCorrection"));
    CHECK(dict.subDict("pressureEquation").get<scalar>("relaxation") == 0.2);
    CHECK_FALSE(dict.subDict("pressureEquation").get<bool>("divergenceSource"));
}

TEST_CASE("#includeEtc prefers $MPS_PROJECT_DIR/etc to the built-in etc folder", "[dictionary]")
{
    const auto project = std::filesystem::temp_directory_path() /
                         ("mps-test-includeEtc-" + std::to_string(::getpid()));
    std::filesystem::create_directories(project / "etc" / "caseDicts" / "paper");
    {
        std::ofstream(project / "etc" / "caseDicts" / "paper" / "mpsSchemes") << "gradientCorrection yes;\n";
    }
    const char* previous = std::getenv("MPS_PROJECT_DIR");
    const std::string saved = previous ? previous : "";
    ::setenv("MPS_PROJECT_DIR", project.c_str(), 1);
    const auto dict = Dictionary::parse("#includeEtc \"caseDicts/paper/mpsSchemes\"\n", "system/mpsSchemes");
    if (previous) {
        ::setenv("MPS_PROJECT_DIR", saved.c_str(), 1);
    } else {
        ::unsetenv("MPS_PROJECT_DIR");
    }
    std::filesystem::remove_all(project);
    CHECK(dict.get<bool>("gradientCorrection"));  // the built-in paper set says no
    CHECK_FALSE(dict.found("wallBoundary"));
}
