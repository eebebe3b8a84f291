#include "core/Case.hpp"

#include "testCaseScratchFolder.hpp"

#include <catch2/catch.hpp>

using namespace mps;
namespace fs = std::filesystem;

TEST_CASE("a case root must be a directory", "[Case]")
{
    const test::ScratchFolder scratch("case-root");
    const fs::path missing = scratch.path() / "nowhere";
    CHECK_THROWS_WITH(Case(missing), "case directory '" + missing.string() + "' does not exist");
    test::writeText(scratch.path() / "file", "x");
    CHECK_THROWS_WITH(Case(scratch.path() / "file"),
                      "case directory '" + (scratch.path() / "file").string() + "' is not a directory");

    fs::create_directories(scratch.path() / "damBreak");
    const Case damBreak(scratch.path() / "damBreak");
    CHECK(damBreak.name() == "damBreak");
    CHECK(Case(scratch.path() / "damBreak/").name() == "damBreak");
    CHECK(Case(scratch.path() / "damBreak" / ".").name() == "damBreak");
    CHECK(damBreak.system() == scratch.path() / "damBreak" / "system");
    CHECK(damBreak.constant() == scratch.path() / "damBreak" / "constant");
    CHECK(damBreak.postProcessing() == scratch.path() / "damBreak" / "postProcessing");
    CHECK(damBreak.timePath("0.1") == scratch.path() / "damBreak" / "0.1");
}

TEST_CASE("time folders are listed numerically, other folders skipped", "[Case]")
{
    const test::ScratchFolder scratch("case-times");
    for (const char* folder : {"10", "0.1", "2", "1e-05", "0.01", "0", "system", "constant",
                               "postProcessing", ".0.1.writing", ".2.old", ".5", "0.5abc", "nan",
                               "inf", "1x", "-0.5", "0.10"}) {
        fs::create_directories(scratch.path() / folder);
    }
    test::writeText(scratch.path() / "3", "a file named like a time is not a time folder");

    std::vector<std::string> names;
    std::vector<double> values;
    for (const auto& time : Case(scratch.path()).times()) {
        names.push_back(time.name);
        values.push_back(time.value);
    }
    CHECK(names == std::vector<std::string>{"-0.5", "0", "1e-05", "0.01", "0.1", "0.10", "2", "10"});
    CHECK(values == std::vector<double>{-0.5, 0, 1e-5, 0.01, 0.1, 0.1, 2, 10});
}

TEST_CASE("case files are read from system/ and constant/", "[Case]")
{
    const test::ScratchFolder scratch("case-files");
    test::writeText(scratch.path() / "system" / "generateDict", "spacing 0.01;\n");
    test::writeText(scratch.path() / "constant" / "transportProperties", "nu 1e-06;\n");
    const Case simulationCase(scratch.path());
    CHECK(simulationCase.readSystem("generateDict").get<scalar>("spacing") == 0.01);
    CHECK(simulationCase.readConstant("transportProperties").get<scalar>("nu") == 1e-6);

    const fs::path missing = scratch.path() / "system" / "controlDict";
    CHECK_THROWS_WITH(simulationCase.readSystem("controlDict"),
                      "cannot find system/controlDict of the case: '" + missing.string() +
                          "' does not exist or is not a file");
    CHECK_THROWS_WITH(simulationCase.readConstant("g"),
                      "cannot find constant/g of the case: '" + (scratch.path() / "constant" / "g").string() +
                          "' does not exist or is not a file");
}
