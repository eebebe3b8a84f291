#include "core/ControlDict.hpp"

#include <cmath>
#include <sstream>

namespace mps {

namespace {

std::string show(scalar value)
{
    std::ostringstream text;
    text.precision(15);
    text << value;
    return text.str();
}

void requirePositive(const Dictionary& dict, std::string_view keyword, scalar value)
{
    if (!(value > 0)) {
        throw dict.error(keyword, "expected a value > 0, got " + show(value));
    }
}

int readPrecision(const Dictionary& dict, std::string_view keyword)
{
    // 17 significant digits make every double round-trip; more only adds noise.
    const int precision = dict.getOrDefault<int>(keyword, 6);
    if (precision < 1 || precision > 17) {
        throw dict.error(keyword, "expected a precision in 1..17, got " + std::to_string(precision));
    }
    return precision;
}

} // namespace

const Selector<ControlDict::StartFrom>& ControlDict::startFroms()
{
    static const Selector<StartFrom> table("startFrom", {
        {"firstTime", StartFrom::firstTime},
        {"startTime", StartFrom::startTime},
        {"latestTime", StartFrom::latestTime},
    });
    return table;
}

const Selector<ControlDict::WriteControl>& ControlDict::writeControls()
{
    static const Selector<WriteControl> table("writeControl", {
        {"timeStep", WriteControl::timeStep},
        {"runTime", WriteControl::runTime},
        {"adjustableRunTime", WriteControl::adjustableRunTime},
    });
    return table;
}

const Selector<ControlDict::CourantSpeed>& ControlDict::courantSpeeds()
{
    static const Selector<CourantSpeed> table("courantSpeed", {
        {"particle", CourantSpeed::particle},
        {"approach", CourantSpeed::approach},
    });
    return table;
}

ControlDict ControlDict::fromDictionary(const Dictionary& dict)
{
    // `application` is informational in OpenFOAM too; it is accepted so copied files read.
    dict.checkKeywords({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT",
                        "writeControl", "writeInterval", "purgeWrite", "writeFormat",
                        "writePrecision", "timeFormat", "timePrecision", "adjustTimeStep", "maxCo",
                        "courantSpeed", "maxDeltaT", "functions"});
    ControlDict control;

    control.startFrom = startFroms().select(dict, "startFrom", "latestTime");
    // As in OpenFOAM, startTime is needed only when the run starts from it.
    control.startTime = control.startFrom == StartFrom::startTime ? dict.get<scalar>("startTime")
                                                                  : dict.getOrDefault<scalar>("startTime", 0);

    const std::string stopAt = dict.getOrDefault<std::string>("stopAt", "endTime");
    if (stopAt != "endTime") {
        const bool openFoamKnows = stopAt == "writeNow" || stopAt == "noWriteNow" || stopAt == "nextWrite";
        throw dict.error("stopAt", (openFoamKnows ? "'" + stopAt + "' is not supported"
                                                  : "unknown value '" + stopAt + "'") +
                                       "; expected endTime (the only stopAt mode of this suite)");
    }

    control.endTime = dict.get<scalar>("endTime");
    if (control.endTime < control.startTime) {
        throw dict.error("endTime", "expected endTime >= startTime (" + show(control.startTime) +
                                        "), got " + show(control.endTime));
    }
    control.deltaT = dict.get<scalar>("deltaT");
    requirePositive(dict, "deltaT", control.deltaT);

    control.writeControl = writeControls().select(dict, "writeControl");
    control.writeInterval = dict.get<scalar>("writeInterval");
    requirePositive(dict, "writeInterval", control.writeInterval);
    if (control.writeControl == WriteControl::timeStep &&
        (control.writeInterval < 1 || control.writeInterval != std::floor(control.writeInterval))) {
        throw dict.error("writeInterval", "expected a whole number of steps >= 1 with writeControl "
                                          "timeStep, got " + show(control.writeInterval));
    }

    control.purgeWrite = dict.getOrDefault<int>("purgeWrite", 0);
    if (control.purgeWrite < 0) {
        throw dict.error("purgeWrite", "expected a number of time folders to keep >= 0 (0 keeps all), got " +
                                           std::to_string(control.purgeWrite));
    }
    control.writeFormat = writeFormats().select(dict, "writeFormat", "ascii");
    control.writePrecision = readPrecision(dict, "writePrecision");

    control.timeFormat = timeFormats().select(dict, "timeFormat", "general");
    control.timePrecision = readPrecision(dict, "timePrecision");

    control.adjustTimeStep = dict.getOrDefault<bool>("adjustTimeStep", false);
    control.maxCo = dict.getOrDefault<scalar>("maxCo", control.maxCo);
    control.maxDeltaT = dict.getOrDefault<scalar>("maxDeltaT", control.maxDeltaT);
    control.courantSpeed = courantSpeeds().select(dict, "courantSpeed", "approach");
    if (control.adjustTimeStep) {
        requirePositive(dict, "maxCo", control.maxCo);
        requirePositive(dict, "maxDeltaT", control.maxDeltaT);
    }

    const Dictionary* functions = dict.findDict("functions");
    control.functions = functions ? *functions : Dictionary(dict.name() + ".functions");
    return control;
}

ControlDict ControlDict::read(const Case& simulationCase)
{
    return fromDictionary(simulationCase.readSystem("controlDict"));
}

} // namespace mps
