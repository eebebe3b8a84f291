#include "numerics/functionObjects/FunctionObject.hpp"

#include "numerics/functionObjects/RigidBodyStateOutput.hpp"
#include "numerics/functionObjects/SolverStatistics.hpp"

#include <cmath>

namespace mps::numerics {

const Selector<FunctionObject::Control>& FunctionObject::controls()
{
    static const Selector<Control> table("function object writeControl", {
        {"timeStep", Control::timeStep},
        {"writeTime", Control::writeTime},
        {"outputTime", Control::writeTime},
        {"runTime", Control::runTime},
        {"adjustableRunTime", Control::runTime},
    });
    return table;
}

FunctionObject::FunctionObject(const FunctionObjectSetup& setup) : name_(setup.name)
{
    const Dictionary& dict = setup.dict;
    control_ = controls().select(dict, "writeControl", "timeStep");
    interval_ = dict.getOrDefault<scalar>("writeInterval", 1);
    if (!(interval_ > 0)) {
        throw dict.error("writeInterval", "expected a positive interval");
    }
    if (control_ == Control::timeStep && interval_ != std::floor(interval_)) {
        throw dict.error("writeInterval", "expected a whole number of steps for writeControl timeStep");
    }
}

void FunctionObject::execute(const ParticleState& state)
{
    if (!dueAfterStep(state.time, state.step, state.deltaT)) {
        return;
    }
    if (control_ == Control::runTime) {
        lastIndex_ = intervalIndex(state.time, state.deltaT);
    }
    sample(state);
}

bool FunctionObject::dueAfterStep(scalar time, label step, scalar deltaT) const
{
    switch (control_) {
    case Control::timeStep:
        return step % static_cast<label>(interval_) == 0;
    case Control::writeTime:
        return false;
    case Control::runTime:
        return intervalIndex(time, deltaT) > lastIndex_;
    }
    return false;
}

// As OpenFOAM's timeControl: the interval index, with half a step of slack so a step landing
// just short of an output time still counts.
label FunctionObject::intervalIndex(scalar time, scalar deltaT) const
{
    return static_cast<label>(std::floor((time + 0.5 * deltaT) / interval_));
}

void FunctionObject::write(const ParticleState& state)
{
    if (control_ == Control::writeTime) {
        sample(state);
    }
}

std::vector<std::string> FunctionObject::commonKeywords()
{
    return {"type", "libs", "enabled", "log", "writeControl", "writeInterval"};
}

const FunctionObjectTypes& solverFunctionObjects()
{
    static const FunctionObjectTypes table("function object type", {
        {"solverStatistics", FunctionObjectConstructor::of<SolverStatistics>},
        {"rigidBodyState", FunctionObjectConstructor::of<RigidBodyStateOutput>},
    });
    return table;
}

std::vector<std::unique_ptr<FunctionObject>> newFunctionObjects(const Dictionary& functions,
                                                                const FunctionObjectTypes& types,
                                                                const Case& simulationCase,
                                                                const CaseLattice& lattice,
                                                                const std::string& startTimeName,
                                                                int writePrecision)
{
    std::vector<std::unique_ptr<FunctionObject>> objects;
    for (const Entry& entry : functions.entries()) {
        if (!entry.isDict()) {
            throw functions.error(entry.keyword(), "function object '" + entry.keyword() +
                                                       "' must be a dictionary { type ...; }");
        }
        const Dictionary& dict = entry.dict();
        if (!dict.getOrDefault<bool>("enabled", true)) {
            continue;
        }
        const FunctionObjectSetup setup{entry.keyword(), dict, simulationCase, lattice, startTimeName, writePrecision};
        objects.push_back(types.select(dict, "type")(setup));
    }
    return objects;
}

} // namespace mps::numerics
