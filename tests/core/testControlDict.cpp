#include "core/ControlDict.hpp"

#include "testCaseScratchFolder.hpp"

#include <catch2/catch.hpp>

using namespace mps;
namespace fs = std::filesystem;

namespace {

const std::string required = "deltaT 0.001;\nendTime 1;\nwriteControl timeStep;\nwriteInterval 10;\n";

ControlDict fromText(const std::string& text)
{
    return ControlDict::fromDictionary(Dictionary::parse(text, "controlDict"));
}

std::string errorOf(const std::string& text)
{
    try {
        fromText(text);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("a realistic controlDict is read with every keyword", "[ControlDict]")
{
    const ControlDict control =
        ControlDict::fromDictionary(Dictionary::readFile(fs::path(MPS_TEST_DATA_DIR) / "core/controlDict/controlDict"));
    CHECK(control.startFrom == ControlDict::StartFrom::startTime);
    CHECK(control.startTime == 0.5);
    CHECK(control.endTime == 2.5);
    CHECK(control.deltaT == 2e-4);
    CHECK(control.writeControl == ControlDict::WriteControl::runTime);
    CHECK(control.writeInterval == 0.05);
    CHECK(control.purgeWrite == 3);
    CHECK(control.writeFormat == WriteFormat::binary);  // from the included file
    CHECK(control.writePrecision == 10);
    CHECK(control.timeFormat == TimeFormat::fixed);
    CHECK(control.timePrecision == 10);  // a macro
    CHECK(control.adjustTimeStep);
    CHECK(control.maxCo == 0.25);
    CHECK(control.courantSpeed == ControlDict::CourantSpeed::approach);
    CHECK(control.maxDeltaT == 1e-3);
    CHECK(control.functions.keywords() == std::vector<std::string>{"probes", "gauges"});
    CHECK(control.functions.subDict("gauges").get<std::vector<scalar>>("positions") == std::vector<scalar>{0.3, 1.0});
    CHECK(control.timeName(0.5) == "0.5000000000");
}

TEST_CASE("controlDict defaults are OpenFOAM's", "[ControlDict]")
{
    const ControlDict control = fromText(required);
    CHECK(control.startFrom == ControlDict::StartFrom::latestTime);
    CHECK(control.startTime == 0);
    CHECK(control.deltaT == 0.001);
    CHECK(control.endTime == 1);
    CHECK(control.writeControl == ControlDict::WriteControl::timeStep);
    CHECK(control.writeInterval == 10);
    CHECK(control.purgeWrite == 0);
    CHECK(control.writeFormat == WriteFormat::ascii);
    CHECK(control.writePrecision == 6);
    CHECK(control.timeFormat == TimeFormat::general);
    CHECK(control.timePrecision == 6);
    CHECK_FALSE(control.adjustTimeStep);
    CHECK(control.maxCo == 1);
    CHECK(control.courantSpeed == ControlDict::CourantSpeed::approach);
    CHECK(control.maxDeltaT == 1e300);
    CHECK(control.functions.empty());
    CHECK(control.timeName(0.1 + 0.2) == "0.3");
}

TEST_CASE("the damBreak tutorial's controlDict reads", "[ControlDict]")
{
    const fs::path tutorial = fs::path(MPS_TEST_DATA_DIR) / "../../tutorials/damBreak";
    const ControlDict control = ControlDict::read(Case(tutorial));
    CHECK(control.writeControl == ControlDict::WriteControl::adjustableRunTime);
    CHECK(control.deltaT > 0);
    CHECK(control.endTime > control.startTime);
}

TEST_CASE("controlDict values are validated with file, line and keyword", "[ControlDict]")
{
    CHECK(errorOf("deltaT -0.001;\nendTime 1;\nwriteControl timeStep;\nwriteInterval 10;\n") ==
          "controlDict:1: keyword 'deltaT' in dictionary 'controlDict': expected a value > 0, got -0.001");
    CHECK(errorOf(required + "startTime 2;\n") ==
          "controlDict:2: keyword 'endTime' in dictionary 'controlDict': expected endTime >= startTime (2), got 1");
    CHECK(errorOf("deltaT 0.001;\nendTime 1;\nwriteControl runTime;\nwriteInterval 0;\n") ==
          "controlDict:4: keyword 'writeInterval' in dictionary 'controlDict': expected a value > 0, got 0");
    CHECK(errorOf("deltaT 0.001;\nendTime 1;\nwriteControl timeStep;\nwriteInterval 2.5;\n") ==
          "controlDict:4: keyword 'writeInterval' in dictionary 'controlDict': expected a whole number of "
          "steps >= 1 with writeControl timeStep, got 2.5");
    CHECK(errorOf(required + "purgeWrite -1;\n") ==
          "controlDict:5: keyword 'purgeWrite' in dictionary 'controlDict': expected a number of time folders "
          "to keep >= 0 (0 keeps all), got -1");
    CHECK(errorOf(required + "writePrecision 18;\n") ==
          "controlDict:5: keyword 'writePrecision' in dictionary 'controlDict': expected a precision in 1..17, got 18");
    CHECK(errorOf(required + "timePrecision 0;\n") ==
          "controlDict:5: keyword 'timePrecision' in dictionary 'controlDict': expected a precision in 1..17, got 0");
    CHECK(errorOf(required + "adjustTimeStep yes;\nmaxCo 0;\n") ==
          "controlDict:6: keyword 'maxCo' in dictionary 'controlDict': expected a value > 0, got 0");
    CHECK(errorOf(required + "adjustTimeStep yes;\nmaxDeltaT -1;\n") ==
          "controlDict:6: keyword 'maxDeltaT' in dictionary 'controlDict': expected a value > 0, got -1");
    CHECK(errorOf(required + "courantSpeed fastest;\n") ==
          "controlDict:5: keyword 'courantSpeed' in dictionary 'controlDict': unknown courantSpeed 'fastest'; "
          "valid names: approach particle");
    CHECK(fromText(required + "maxCo 0;\n").maxCo == 0);  // irrelevant without adjustTimeStep
    CHECK(errorOf(required + "stopAt writeNow;\n") ==
          "controlDict:5: keyword 'stopAt' in dictionary 'controlDict': 'writeNow' is not supported; "
          "expected endTime (the only stopAt mode of this suite)");
    CHECK(errorOf(required + "stopAt never;\n") ==
          "controlDict:5: keyword 'stopAt' in dictionary 'controlDict': unknown value 'never'; "
          "expected endTime (the only stopAt mode of this suite)");
}

TEST_CASE("controlDict reports missing, unknown and mistyped keywords", "[ControlDict]")
{
    // The dictionary library words these; here it matters that they name the keyword and file.
    CHECK_THROWS_WITH(fromText("endTime 1;\nwriteControl timeStep;\nwriteInterval 1;\n"),
                      Catch::Contains("keyword 'deltaT' is undefined in dictionary 'controlDict'"));
    CHECK_THROWS_WITH(fromText("deltaT 1;\nwriteControl timeStep;\nwriteInterval 1;\n"),
                      Catch::Contains("keyword 'endTime' is undefined"));
    CHECK_THROWS_WITH(fromText("deltaT 1;\nendTime 1;\nwriteInterval 1;\n"),
                      Catch::Contains("keyword 'writeControl' is undefined"));
    CHECK_THROWS_WITH(fromText("deltaT 1;\nendTime 1;\nwriteControl timeStep;\n"),
                      Catch::Contains("keyword 'writeInterval' is undefined"));
    CHECK_THROWS_WITH(fromText(required + "startFrom startTime;\n"), Catch::Contains("keyword 'startTime' is undefined"));

    CHECK_THROWS_WITH(fromText(required + "endtime 2;\n"),
                      Catch::StartsWith("controlDict:5:") && Catch::Contains("endtime") && Catch::Contains("'endTime'"));
    CHECK_THROWS_WITH(fromText(required + "writeFormat binray;\n"),
                      Catch::StartsWith("controlDict:5:") && Catch::Contains("binray") && Catch::Contains("binary"));
    CHECK_THROWS_WITH(fromText("deltaT 0.001;\nendTime 1;\nwriteControl cpuTime;\nwriteInterval 1;\n"),
                      Catch::StartsWith("controlDict:3:") && Catch::Contains("cpuTime"));
    CHECK_THROWS_WITH(fromText(required + "deltaT small;\n"), Catch::StartsWith("controlDict:5:") && Catch::Contains("deltaT"));
    CHECK_THROWS_WITH(fromText(required + "adjustTimeStep perhaps;\n"),
                      Catch::StartsWith("controlDict:5:") && Catch::Contains("adjustTimeStep"));
    CHECK_THROWS_WITH(fromText(required + "functions ();\n"),
                      Catch::StartsWith("controlDict:5:") && Catch::Contains("expected a sub-dictionary"));
}

TEST_CASE("ControlDict::read finds system/controlDict of the case", "[ControlDict]")
{
    const test::ScratchFolder scratch("controldict-case");
    CHECK_THROWS_WITH(ControlDict::read(Case(scratch.path())), Catch::Contains("cannot find system/controlDict"));
    test::writeText(scratch.path() / "system/controlDict", required);
    CHECK(ControlDict::read(Case(scratch.path())).writeInterval == 10);
}
