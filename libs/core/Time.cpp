#include "core/Time.hpp"

#include "core/TimeFolder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace mps {

namespace {

// The time folder the run starts from.
TimeDirectory startFolder(const Case& simulationCase, const ControlDict& control)
{
    const auto times = simulationCase.times();
    if (times.empty()) {
        throw Error("no time folder in case " + simulationCase.root().string() +
                    " (expected 0/ with the fields position, U, p and type)");
    }
    switch (control.startFrom) {
    case ControlDict::StartFrom::firstTime:
        return times.front();
    case ControlDict::StartFrom::latestTime:
        return times.back();
    case ControlDict::StartFrom::startTime:
        break;
    }
    const auto found = std::find_if(times.begin(), times.end(), [&](const TimeDirectory& t) {
        return std::abs(t.value - control.startTime) <= 1e-12 * std::max(1.0, std::abs(t.value));
    });
    if (found == times.end()) {
        std::string available;
        for (const auto& t : times) {
            available += " " + t.name;
        }
        throw Error("startFrom startTime: no time folder for startTime " + std::to_string(control.startTime) +
                        "; available:" + available,
                    {(simulationCase.system() / "controlDict").string(), 0});
    }
    return *found;
}

} // namespace

Time::Time(const Case& simulationCase, const ControlDict& control) : case_(simulationCase), control_(control)
{
    const TimeDirectory start = startFolder(case_, control_);
    startTimeName_ = start.name;
    startValue_ = start.value;
    value_ = start.value;
    oldValue_ = start.value;
    const Dictionary uniform = readUniformTime(case_, start.name);
    index_ = uniform.getOrDefault<label>("index", 0);
    deltaT_ = uniform.getOrDefault<scalar>("deltaT", 0);
}

bool Time::run() const
{
    // A state under the end time's name is the end, also when timePrecision rounds that
    // name below endTime: stepping on would write the same folder again and again.
    return value_ < control_.endTime - endTolerance() && timeName() != control_.timeName(control_.endTime);
}

void Time::adjustDeltaT(scalar speed, scalar l0)
{
    scalar dt = control_.deltaT;
    if (control_.adjustTimeStep) {
        dt = control_.maxDeltaT;
        if (speed > 0) {
            dt = std::min(dt, control_.maxCo * l0 / speed);
        }
    }
    // Meet the next write time (adjustableRunTime) and the end time exactly, in equal steps.
    scalar target = control_.endTime;
    if (control_.writeControl == ControlDict::WriteControl::adjustableRunTime) {
        const scalar interval = control_.writeInterval;
        const scalar nextWrite = interval * (std::floor(value_ / interval + 1e-6) + 1);
        target = std::min(target, nextWrite);
    }
    const scalar remaining = target - value_;
    if (remaining > 0) {
        const scalar steps = std::ceil(remaining / dt * (1 - 1e-9));
        dt = remaining / std::max(steps, 1.0);
    }
    if (dt < 1e-6 * (control_.adjustTimeStep ? control_.maxDeltaT : control_.deltaT)) {
        std::ostringstream s;
        s << "time step collapsed to " << dt << " s at time " << value_ << ", step " << index_ + 1
          << " (the Courant speed is " << speed << " m/s): the flow has blown up; the last state written is valid";
        throw Error(s.str());
    }
    deltaT_ = dt;
}

Time& Time::operator++()
{
    oldValue_ = value_;
    value_ = oldValue_ + deltaT_;
    ++index_;
    ++stepsSinceWrite_;
    const scalar interval = control_.writeInterval;
    switch (control_.writeControl) {
    case ControlDict::WriteControl::timeStep:
        writeTime_ = stepsSinceWrite_ >= static_cast<label>(std::llround(interval));
        break;
    case ControlDict::WriteControl::runTime:
    case ControlDict::WriteControl::adjustableRunTime:
        writeTime_ = std::floor(value_ / interval + 1e-6) > std::floor(oldValue_ / interval + 1e-6);
        break;
    }
    if (!run()) {
        value_ = control_.endTime;
        writeTime_ = true;
    }
    if (writeTime_) {
        // The time of a written state is the value its folder name says.
        value_ = std::stod(timeName());
    }
    return *this;
}

scalar Time::fractionDone() const
{
    const scalar span = control_.endTime - startValue_;
    return span > 0 ? (value_ - startValue_) / span : 1;
}

void Time::write(const std::function<void(const std::string& timeName)>& writer, bool ownsFolders)
{
    const std::string name = timeName();
    writer(name);
    stepsSinceWrite_ = 0;
    if (control_.purgeWrite == 0 || !ownsFolders) {
        return;  // every folder is kept: nothing to remember
    }
    written_.push_back(name);
    while (written_.size() > static_cast<std::size_t>(control_.purgeWrite)) {
        std::filesystem::remove_all(case_.timePath(written_.front()));
        written_.pop_front();
    }
}

} // namespace mps
