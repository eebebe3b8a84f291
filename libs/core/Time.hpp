#pragma once
// Description
//     The run's clock, as OpenFOAM's Time: where the run starts (controlDict's startFrom),
//     the current time and step index, the time step and the decision to write.
//       - The step: deltaT, or with adjustTimeStep min(maxDeltaT, maxCo l0 / V) for the
//         Courant speed V the solver gives, shortened into equal steps so that the next
//         adjustableRunTime write time and endTime are met exactly. A step below 1e-6 of
//         maxDeltaT (deltaT) means the flow has blown up: an Error naming time and step.
//       - Writing: every writeInterval steps (timeStep) or seconds (runTime,
//         adjustableRunTime), and at endTime. A written time is the value its folder name
//         says, so a run restarted from the folder continues from exactly that time.
//       - purgeWrite N > 0 keeps the last N time folders this run wrote (the start folder
//         is never removed); 0 keeps all.
//     The step follows from the state alone, so a run split in two gives the result of one.
//
// Usage (a solver's loop)
//     Time runTime(simulationCase, control);
//     while (runTime.run()) {
//         runTime.adjustDeltaT(courantSpeed, l0);
//         ++runTime;
//         advance(runTime.oldValue(), runTime.deltaT());   // t^n to t^(n+1) = runTime.value()
//         if (runTime.writeTime()) {
//             runTime.write([&](const std::string& timeName) { writeTimeFolder(..., timeName, ...); });
//         }
//     }

#include "core/Case.hpp"
#include "core/ControlDict.hpp"

#include <deque>
#include <functional>
#include <string>

namespace mps {

class Time {
public:
    // Picks the start folder among the case's time folders by startFrom, and reads the
    // step index and deltaT of its uniform/time.
    Time(const Case& simulationCase, const ControlDict& control);

    const ControlDict& control() const { return control_; }
    const std::string& startTimeName() const { return startTimeName_; }
    scalar startValue() const { return startValue_; }

    // Whether a step is left before endTime.
    bool run() const;

    // Chooses the next step for the Courant speed `speed` (m/s) on the length `l0`.
    void adjustDeltaT(scalar speed, scalar l0);
    // Takes the step: value() becomes the new time, timeIndex() grows by one, and
    // writeTime() says whether the new state is written.
    Time& operator++();

    scalar value() const { return value_; }
    scalar oldValue() const { return oldValue_; }  // the start of the step last taken
    label timeIndex() const { return index_; }
    scalar deltaT() const { return deltaT_; }
    bool writeTime() const { return writeTime_; }
    std::string timeName() const { return control_.timeName(value_); }
    // The share of the run's simulated time done, 0 to 1.
    scalar fractionDone() const;

    // Writes the current state with `writer` (given the folder name), then removes the
    // oldest folders this run wrote beyond purgeWrite, unless `ownsFolders` is false (the
    // processes of a parallel run other than the master, which writes).
    void write(const std::function<void(const std::string& timeName)>& writer, bool ownsFolders = true);

private:
    scalar endTolerance() const { return 1e-9 * std::max(1.0, std::abs(control_.endTime)); }

    Case case_;
    ControlDict control_;
    std::string startTimeName_;
    scalar startValue_ = 0;
    scalar value_ = 0;
    scalar oldValue_ = 0;
    label index_ = 0;
    scalar deltaT_ = 0;
    label stepsSinceWrite_ = 0;
    bool writeTime_ = false;
    std::deque<std::string> written_;  // by this run, oldest first (with purgeWrite only)
};

} // namespace mps
