// The run's clock: where a run starts, the time step it takes (Courant limit, maxDeltaT,
// equal steps onto write and end times), when it writes, what purgeWrite keeps, and the
// error when the step collapses.

#include "core/Time.hpp"

#include "testCaseScratchFolder.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mps;
namespace fs = std::filesystem;

namespace {

ControlDict controlOf(const std::string& text)
{
    return ControlDict::fromDictionary(Dictionary::parse(text, "controlDict"));
}

// A case with empty time folders of these names; `index` goes to each one's uniform/time.
Case caseWith(const test::ScratchFolder& scratch, const std::vector<std::pair<std::string, label>>& folders)
{
    for (const auto& [name, index] : folders) {
        test::writeText(scratch.path() / name / "uniform" / "time",
                        "index " + std::to_string(index) + ";\ndeltaT 0.001;\n");
    }
    return Case(scratch.path());
}

// Runs the clock to the end at a constant Courant speed; the written times, by name.
std::vector<std::string> writtenTimes(Time& runTime, scalar speed, scalar l0)
{
    std::vector<std::string> names;
    while (runTime.run()) {
        runTime.adjustDeltaT(speed, l0);
        ++runTime;
        if (runTime.writeTime()) {
            runTime.write([&](const std::string& name) { names.push_back(name); });
        }
    }
    return names;
}

} // namespace

TEST_CASE("the run starts from the folder startFrom names", "[Time]")
{
    const test::ScratchFolder scratch("time-start");
    const Case simulationCase = caseWith(scratch, {{"0", 0}, {"0.5", 50}, {"1", 100}});
    const std::string common = "deltaT 0.01;\nendTime 2;\nwriteControl timeStep;\nwriteInterval 10;\n";

    const Time latest(simulationCase, controlOf(common));
    CHECK(latest.startTimeName() == "1");
    CHECK(latest.value() == 1);
    CHECK(latest.timeIndex() == 100);
    CHECK(Time(simulationCase, controlOf(common + "startFrom firstTime;\n")).startTimeName() == "0");
    const Time middle(simulationCase, controlOf(common + "startFrom startTime;\nstartTime 0.5;\n"));
    CHECK(middle.startTimeName() == "0.5");
    CHECK(middle.timeIndex() == 50);
    CHECK_THROWS_WITH(Time(simulationCase, controlOf(common + "startFrom startTime;\nstartTime 0.7;\n")),
                      Catch::Contains("no time folder for startTime 0.7") && Catch::Contains("available: 0 0.5 1"));

    const test::ScratchFolder empty("time-empty");
    CHECK_THROWS_WITH(Time(Case(empty.path()), controlOf(common)), Catch::Contains("no time folder in case"));
}

TEST_CASE("the Courant step is capped by maxDeltaT and shortened onto write and end times", "[Time]")
{
    const test::ScratchFolder scratch("time-step");
    const Case simulationCase = caseWith(scratch, {{"0", 0}});
    const ControlDict control = controlOf("deltaT 1;\nendTime 0.25;\nwriteControl adjustableRunTime;\n"
                                          "writeInterval 0.1;\nadjustTimeStep yes;\nmaxCo 0.2;\nmaxDeltaT 0.03;\n");
    Time runTime(simulationCase, control);
    // l0 0.01 at 1 m/s: Co 0.2 allows 2 ms.
    runTime.adjustDeltaT(1.0, 0.01);
    CHECK(runTime.deltaT() == Approx(0.002).epsilon(1e-12));
    // At rest maxDeltaT rules, shortened into equal steps onto the write time 0.1: 4 x 0.025.
    runTime.adjustDeltaT(0, 0.01);
    CHECK(runTime.deltaT() == Approx(0.025).epsilon(1e-12));

    Time atRest(simulationCase, control);
    std::vector<scalar> steps;
    std::vector<std::string> written;
    while (atRest.run()) {
        atRest.adjustDeltaT(0, 0.01);
        ++atRest;
        steps.push_back(atRest.deltaT());
        if (atRest.writeTime()) {
            atRest.write([&](const std::string& name) { written.push_back(name); });
        }
    }
    CHECK(written == std::vector<std::string>{"0.1", "0.2", "0.25"});
    CHECK(atRest.value() == 0.25);  // the end time exactly
    CHECK(atRest.timeIndex() == 10);  // 4 + 4 steps to 0.2, then 2 x 0.025 to 0.25
    CHECK(steps.front() == Approx(0.025).epsilon(1e-12));
    CHECK(steps.back() == Approx(0.025).epsilon(1e-12));
}

TEST_CASE("each writeControl writes where OpenFOAM's does", "[Time]")
{
    const test::ScratchFolder scratch("time-write");
    const Case simulationCase = caseWith(scratch, {{"0", 0}});
    SECTION("timeStep: every writeInterval steps, and the end")
    {
        Time runTime(simulationCase, controlOf("deltaT 0.01;\nendTime 0.095;\nwriteControl timeStep;\nwriteInterval 4;\n"));
        // Fixed steps of 0.01 to 0.095: the last one shortened, all ten equal (0.0095).
        const auto names = writtenTimes(runTime, 0, 1);
        CHECK(names == std::vector<std::string>{"0.038", "0.076", "0.095"});
    }
    SECTION("runTime: at the first step past each multiple of writeInterval")
    {
        Time runTime(simulationCase, controlOf("deltaT 0.03;\nendTime 0.2;\nwriteControl runTime;\nwriteInterval 0.05;\n"));
        // Steps of 0.2/7 (equal steps onto endTime): 0.0286 0.0571 0.0857 0.114 0.143 0.171 0.2.
        const auto names = writtenTimes(runTime, 0, 1);
        CHECK(names == std::vector<std::string>{"0.0571429", "0.114286", "0.171429", "0.2"});
    }
}

TEST_CASE("a written time is the value of its folder name", "[Time]")
{
    const test::ScratchFolder scratch("time-name");
    const Case simulationCase = caseWith(scratch, {{"0", 0}});
    Time runTime(simulationCase, controlOf("deltaT 0.03;\nendTime 0.1;\nwriteControl timeStep;\nwriteInterval 1;\n"
                                           "timePrecision 3;\n"));
    runTime.adjustDeltaT(0, 1);
    ++runTime;  // 0.1 / 4 steps: 0.025, not yet the end
    CHECK(runTime.writeTime());
    CHECK(runTime.timeName() == "0.025");
    runTime.adjustDeltaT(0, 1);
    ++runTime;  // 0.05
    runTime.adjustDeltaT(0, 1);
    ++runTime;  // 0.075
    CHECK(runTime.value() == std::stod(runTime.timeName()));
    CHECK(runTime.fractionDone() == Approx(0.75));
}

TEST_CASE("an end time that its folder name rounds ends the run there", "[Time]")
{
    // endTime with 17 digits, timePrecision 6: the end's folder is "0.0011335", below
    // endTime. The run ends there after its 6 equal steps instead of stepping on in ever
    // smaller steps, each writing that folder again.
    const test::ScratchFolder scratch("time-rounded-end");
    const Case simulationCase = caseWith(scratch, {{"0", 0}});
    Time runTime(simulationCase, controlOf("deltaT 0.00020609140284562414;\nendTime 0.0011335027156509328;\n"
                                           "writeControl adjustableRunTime;\nwriteInterval 1e9;\n"
                                           "timePrecision 6;\n"));
    std::vector<std::string> names;
    for (int step = 0; runTime.run() && step < 100; ++step) {  // bounded: the fault never ended
        runTime.adjustDeltaT(0, 1);
        ++runTime;
        if (runTime.writeTime()) {
            runTime.write([&](const std::string& name) { names.push_back(name); });
        }
    }
    CHECK(names == std::vector<std::string>{"0.0011335"});
    CHECK(runTime.timeIndex() == 6);
    CHECK_FALSE(runTime.run());
    // A restart from that folder has nothing to do.
    const test::ScratchFolder restart("time-rounded-end-restart");
    const Case restarted = caseWith(restart, {{"0", 0}, {"0.0011335", 6}});
    CHECK_FALSE(Time(restarted, controlOf("deltaT 0.0002;\nendTime 0.0011335027156509328;\nwriteControl timeStep;\n"
                                          "writeInterval 1;\ntimePrecision 6;\n")).run());
}

TEST_CASE("purgeWrite keeps the last folders the run wrote, never the start", "[Time]")
{
    const test::ScratchFolder scratch("time-purge");
    const Case simulationCase = caseWith(scratch, {{"0", 0}});
    Time runTime(simulationCase, controlOf("deltaT 0.1;\nendTime 0.5;\nwriteControl timeStep;\nwriteInterval 1;\n"
                                           "purgeWrite 2;\n"));
    while (runTime.run()) {
        runTime.adjustDeltaT(0, 1);
        ++runTime;
        runTime.write([&](const std::string& name) { fs::create_directories(simulationCase.timePath(name)); });
    }
    std::vector<std::string> left;
    for (const auto& time : simulationCase.times()) {
        left.push_back(time.name);
    }
    CHECK(left == std::vector<std::string>{"0", "0.4", "0.5"});
}

TEST_CASE("a collapsing time step is an error naming time, step and speed", "[Time]")
{
    const test::ScratchFolder scratch("time-collapse");
    const Case simulationCase = caseWith(scratch, {{"0", 7}});
    Time runTime(simulationCase, controlOf("deltaT 1;\nendTime 1;\nwriteControl timeStep;\nwriteInterval 1;\n"
                                           "adjustTimeStep yes;\nmaxCo 0.2;\nmaxDeltaT 0.001;\n"));
    runTime.adjustDeltaT(1e4, 0.01);  // 2e-7 s: still 2e-4 of maxDeltaT, above the 1e-6 that means collapse
    CHECK(runTime.deltaT() == Approx(2e-7));
    CHECK_THROWS_WITH(runTime.adjustDeltaT(1e7, 0.01),
                      "time step collapsed to 2e-10 s at time 0, step 8 (the Courant speed is 1e+07 m/s): the flow "
                      "has blown up; the last state written is valid");
}
