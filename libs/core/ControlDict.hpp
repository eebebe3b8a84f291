#pragma once
// Description
//     system/controlDict, with OpenFOAM's keywords and meanings, read and checked once.
//
// Usage
//     startFrom       latestTime;     // firstTime | startTime | latestTime
//     startTime       0;
//     stopAt          endTime;
//     endTime         2;
//     deltaT          1e-4;
//     writeControl    adjustableRunTime;  // timeStep | runTime | adjustableRunTime
//     writeInterval   0.05;
//     purgeWrite      0;
//     writeFormat     binary;         // ascii | binary
//     writePrecision  8;
//     timeFormat      general;        // general | fixed | scientific
//     timePrecision   6;
//     adjustTimeStep  yes;
//     maxCo           0.2;
//     courantSpeed    approach;       // particle | approach: the speed in Co = speed dt / l0
//     maxDeltaT       0.001;
//     functions       { }

#include "core/Case.hpp"
#include "core/Dictionary.hpp"
#include "core/FieldFile.hpp"
#include "core/Selector.hpp"
#include "core/TimeName.hpp"

namespace mps {

struct ControlDict {
    enum class StartFrom { firstTime, startTime, latestTime };
    enum class WriteControl { timeStep, runTime, adjustableRunTime };
    // particle: the fastest fluid particle's speed; approach: also the fastest approach of
    // two neighbours (ApproachSpeed.hpp), up to twice that where fronts meet head-on (the
    // default: two fronts meeting head-on must not squeeze a pair through in one step).
    enum class CourantSpeed { particle, approach };
    static const Selector<StartFrom>& startFroms();
    static const Selector<WriteControl>& writeControls();
    static const Selector<CourantSpeed>& courantSpeeds();

    StartFrom startFrom = StartFrom::latestTime;
    scalar startTime = 0;
    scalar endTime = 0;
    scalar deltaT = 0;
    WriteControl writeControl = WriteControl::timeStep;
    scalar writeInterval = 1;   // steps for timeStep, seconds otherwise
    int purgeWrite = 0;
    WriteFormat writeFormat = WriteFormat::ascii;
    int writePrecision = 6;
    TimeFormat timeFormat = TimeFormat::general;
    int timePrecision = 6;
    bool adjustTimeStep = false;
    scalar maxCo = 1;
    CourantSpeed courantSpeed = CourantSpeed::approach;
    scalar maxDeltaT = 1e300;
    Dictionary functions;

    // Reads and validates (deltaT > 0, endTime >= startTime, writeInterval > 0,
    // maxCo > 0 and maxDeltaT > 0 when adjustTimeStep, precisions in 1..17, ...);
    // unknown keywords are reported with the closest valid spelling.
    static ControlDict read(const Case& simulationCase);
    static ControlDict fromDictionary(const Dictionary& dict);

    std::string timeName(scalar time) const { return mps::timeName(time, timeFormat, timePrecision); }
};

} // namespace mps
