#pragma once
// Description
//     Run-time post-processing, as OpenFOAM's function objects. Each entry of controlDict's
//     `functions` is a dictionary naming a `type`; the object samples a particle state and
//     appends rows to its files in postProcessing/<name>/<startTime>/. Inside mpsSolve it
//     is given the state after every step and at every write time, and samples when its
//     writeControl says so; over written time folders (mpsProbes) it samples every state
//     it is given. One hierarchy serves both: the solver's own objects (solverStatistics,
//     numerics/functionObjects) and the samplers of libs/post (probes, waveGauges,
//     surgeFront), each family registered in its own selector (solverFunctionObjects(),
//     post::postFunctionObjects()); a tool runs the families it can feed.
//
//     Every type takes (OpenFOAM's names):
//       writeControl   timeStep (default): every writeInterval steps (default 1);
//                      writeTime (or outputTime): at the solver's write times;
//                      runTime or adjustableRunTime: every writeInterval seconds of
//                      simulated time
//       writeInterval  steps, or seconds
//       enabled        no: the entry is skipped
//     An unknown type is fatal and lists the valid ones with the closest.
//
// Usage (system/controlDict)
//     functions
//     {
//         statistics { type solverStatistics; }
//         probes1    { type probes; fields (p); probeLocations ((1.61 0.003 0)); writeControl timeStep; writeInterval 1; }
//     }

#include "core/Case.hpp"
#include "core/CaseLattice.hpp"
#include "core/ParticleFields.hpp"
#include "core/Selector.hpp"
#include "numerics/neighbours/NeighbourList.hpp"
#include "numerics/operators/KernelConstants.hpp"

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace mps::numerics {

class ModelTable;

// What the solver knows of a step beyond the particles. The neighbour list, number density
// and free-surface flags are those of the step's predicted positions (the pressure solve's);
// in a parallel run the list is empty unless an object needsNeighbours().
struct SolverStep {
    const KernelConstants& kernel;
    const NeighbourList& neighbours;
    std::span<const scalar> numberDensity;
    std::span<const std::uint8_t> freeSurface;
    int pressureIterations = 0;
    bool pressureConverged = true;
    // Fluid particles removed since the run started; outflow: those of them that left
    // through the domain's open faces.
    label removedParticles = 0;
    label outflowParticles = 0;
    const ModelTable* models = nullptr;  // the run's models, for those that report their state
};

// One particle state: after a solver step (positions, velocities and pressures final), or
// read from a time folder.
struct ParticleState {
    scalar time = 0;
    label step = 0;  // the step index (uniform/time's, over time folders)
    scalar deltaT = 0;
    const ParticleFields& particles;
    const SolverStep* solver = nullptr;  // null over written time folders
};

// What every function object is built from.
struct FunctionObjectSetup {
    const std::string& name;  // the entry's keyword
    const Dictionary& dict;   // the entry's dictionary
    const Case& simulationCase;
    const CaseLattice& lattice;
    std::string startTimeName;  // output goes to postProcessing/<name>/<startTimeName>/
    int writePrecision = 6;     // controlDict's, as OpenFOAM's probes use it

    std::filesystem::path outputFolder() const
    {
        return simulationCase.postProcessing() / name / startTimeName;
    }
};

class FunctionObject {
public:
    // Reads writeControl and writeInterval.
    explicit FunctionObject(const FunctionObjectSetup& setup);
    virtual ~FunctionObject() = default;
    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    const std::string& name() const { return name_; }

    // After every solver step: samples when a timeStep or runTime writeControl asks.
    // Remembers the last run-time interval sampled, so call it once per step.
    void execute(const ParticleState& state);
    // Whether execute() would sample after a step at this time, index and step length
    // (a parallel run gathers the particles only then).
    bool dueAfterStep(scalar time, label step, scalar deltaT) const;
    // At the solver's write times: samples with writeControl writeTime.
    void write(const ParticleState& state);
    // Samples this state: one row in each of the object's files.
    virtual void sample(const ParticleState& state) = 0;
    // Whether sample() reads the solver's neighbour list (a parallel run finds the list of
    // the gathered particles only for the objects that do).
    virtual bool needsNeighbours() const { return false; }
    // Once, when the run ends.
    virtual void end() {}

    // The keywords every type accepts besides its own.
    static std::vector<std::string> commonKeywords();

private:
    enum class Control { timeStep, writeTime, runTime };
    static const Selector<Control>& controls();
    // The run-time interval a time falls in, with half a step of slack (runTime control).
    label intervalIndex(scalar time, scalar deltaT) const;

    std::string name_;
    Control control_ = Control::timeStep;
    scalar interval_ = 1;
    label lastIndex_ = -1;
};

using FunctionObjectConstructor = Factory<FunctionObject, const FunctionObjectSetup&>;
using FunctionObjectTypes = Selector<FunctionObjectConstructor::Function>;

// The function objects of the solver library (solverStatistics, rigidBodyState); they
// need a SolverStep.
const FunctionObjectTypes& solverFunctionObjects();

// One object per enabled entry of `functions` (controlDict's), in file order, each of a
// type in `types`; an entry that is not a dictionary, or of an unknown type, is an Error.
std::vector<std::unique_ptr<FunctionObject>> newFunctionObjects(const Dictionary& functions,
                                                                const FunctionObjectTypes& types,
                                                                const Case& simulationCase,
                                                                const CaseLattice& lattice,
                                                                const std::string& startTimeName,
                                                                int writePrecision);

} // namespace mps::numerics
