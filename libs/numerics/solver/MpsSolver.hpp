#pragma once
// Description
//     The MPS time loop of Sun, Djidjeli, Xing, Cheng & Javed ("Some modifications of MPS
//     method for incompressible free surface flow"): reads a case, advances the particles
//     by the projection method and writes time folders. One step, each stage in its file:
//       1. neighbours at r^n and n^n (only when ECS, collision or an explicit model needs
//          them); collision models on velocities; explicit models' accelerations
//       2. prediction: u* = u^n + dt (f + explicit accelerations), r* = r^n + dt u*;
//          moving walls placed where they are at the end of the step
//       3. neighbours and number density n* at r*; free-surface detection
//       4. assembly and solve of <lap p> = rho (n0 - n*)/(n0 dt^2) + ECS, p = 0 on the surface,
//          with the walls of the case's wall treatment (walls/WallTreatment.hpp)
//       5. correction: u^(n+1) = u* - dt <grad p>/rho, r^(n+1) = r^n + dt u^(n+1)
//       6. shifting models on positions; particles outside the domain are removed
//     With several processes (mpsSolve -parallel, solver/ParallelRun.hpp) each runs these
//     stages on the particles of its subdomain and halo copies of its neighbours', which
//     are updated after each stage that changes what a neighbour reads; the pressure
//     equation is one system over all, and the master gathers, samples and writes.
//     Every step is checked (non-finite values, pressure solves that do not converge)
//     before anything is written, so a failing run never leaves a bad time folder. The
//     clock, the time step and the write decisions are core/Time.hpp's.
//
//     Each time folder also holds the label field `freeSurface` (1 on the free surface of
//     the step's predicted positions). Restart state written with each time folder: the
//     field `nPrevious` (n^n, for the ECS of the next step), and in uniform/time the step
//     index, deltaT and the particles removed so far (and of them the outflow); moving
//     walls (models/RigidBodies.hpp) add their reference positions `position0`, and the
//     models their state (writeState). The time step follows from the state alone (CFL
//     on the current velocities, shortened to meet write and end times), so a run split
//     in two gives the result of one run.
//
// Usage
//     const mps::numerics::FunctionObjectTypes types("function object type",
//         mps::numerics::solverFunctionObjects(), mps::post::postFunctionObjects());
//     mps::numerics::MpsSolver solver(mps::Case(root), types, std::cout);
//     solver.run();

#include "core/Case.hpp"
#include "core/CaseLattice.hpp"
#include "core/ParticleFields.hpp"
#include "core/Time.hpp"
#include "numerics/StepContext.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/models/ModelTable.hpp"
#include "numerics/neighbours/NeighbourSearch.hpp"
#include "numerics/operators/KernelConstants.hpp"
#include "numerics/pressure/PressurePoisson.hpp"
#include "numerics/pressure/PressureSolver.hpp"
#include "numerics/solver/Domain.hpp"
#include "numerics/solver/MpsSchemes.hpp"
#include "numerics/solver/ParallelRun.hpp"
#include "numerics/solver/RunawayLimits.hpp"
#include "numerics/solver/StageTimers.hpp"
#include "numerics/walls/WallTreatment.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace mps::numerics {

struct RunSummary {
    label steps = 0;
    scalar wallTime = 0;            // seconds
    scalar fluidParticleSteps = 0;  // sum over steps of the fluid particle count
    label removedParticles = 0;     // all, outflow included
    label outflowParticles = 0;     // through the domain's open faces
    int pressureFailures = 0;       // non-converged solves (warnings)
};

class MpsSolver {
public:
    // `functionObjectTypes`: the function object types the run may name (the tool's families).
    // `processes`: the processes of a parallel run (ParallelRun.hpp), or null for one.
    MpsSolver(Case simulationCase, const FunctionObjectTypes& functionObjectTypes, std::ostream& log,
              const parallel::Communicator* processes = nullptr);
    ~MpsSolver();

    // Runs from the start time to endTime; throws mps::Error on a fatal failure.
    RunSummary run();

    const StageTimers& timers() const { return timers_; }
    const ParticleFields& particles() const { return particles_; }
    const KernelConstants& kernel() const { return kernel_; }
    scalar time() const { return runTime_.value(); }

private:
    void readStartState();
    void checkDomainHoldsFluid() const;
    // Parallel runs, before each step: migration, the halo, and the neighbours of the
    // particles with their copies.
    void prepareStep();
    void logSetup();
    void logSummary(const RunSummary& summary);
    // The speed of the Courant number (courantSpeed of system/controlDict).
    scalar courantSpeed() const;
    // Fluid or moving wall (walls at rest have U = 0).
    scalar maxParticleSpeed() const;
    // The neighbour list of the particles as they are now (after any were removed).
    const NeighbourList& currentNeighbours() const;
    StepContext stepContext(const NeighbourList& neighbours);

    // Makes the next step depend on nothing but the state as written (or as read at the
    // start), so that a run restarted from a written time takes the steps an
    // uninterrupted one takes: a Verlet search rebuilds, and the approach Courant speed
    // gets the neighbours of the current positions.
    void startFromCurrentState();
    // One step from runTime_.oldValue() to runTime_.value(), stage by stage.
    void advance();
    void startOfStepForces();   // neighbours and n at r^n; collision and explicit models
    void predict();             // u*, r*
    void findNeighbours();      // neighbours and n* at r*
    void detectFreeSurface();
    void assemblePressure();
    void solvePressure();
    // pressureEquation compressibilityMeanTime: p's moving mean, the compressibility term's reference.
    void updateMeanPressure();
    void correct();             // u^(n+1), r^(n+1)
    void shift();
    void check();               // finite values, particles removed, runaway

    void checkFinite(const char* stage) const;
    // Throws `failure` where it is not empty, and on the other processes of a parallel run
    // an error saying another failed; nothing when no process failed.
    void failTogether(const std::string& failure) const;
    // Parallel runs: no particle moved so far in the step that the halo missed a neighbour.
    void checkHaloMargin() const;
    void removeEscapedParticles();
    void checkRunaway() const;  // fatal when too many particles are lost
    void logStep(scalar speed) const;
    void write();
    // Calls execute or write of every function object with the state of the last step.
    void callFunctionObjects(void (FunctionObject::*call)(const ParticleState&));
    void callFunctionObjectsOnMaster(void (FunctionObject::*call)(const ParticleState&));

    Case case_;
    std::ostream& log_;
    Time runTime_;
    CaseLattice lattice_;
    MpsSchemes schemes_;
    KernelConstants kernel_;
    scalar rho_ = 0;
    PressureSolverSettings pressureSettings_;
    RunawayLimits runaway_;
    scalar defaultMaxSpeed_ = 0;  // the runaway speed limit unless mpsSolution sets one (RunawayLimits.hpp)
    int threads_ = 1;
    std::unique_ptr<WallTreatment> walls_;
    std::unique_ptr<PressureSolver> pressureSolver_;
    std::unique_ptr<ModelTable> models_;
    std::unique_ptr<NeighbourSearch> search_;
    std::vector<std::unique_ptr<FunctionObject>> functionObjects_;  // on the master only
    std::unique_ptr<ParallelRun> parallel_;  // null on one process
    ParticleFields gathered_;                // parallel: all particles, on the master
    std::optional<NeighbourList> gatheredList_;
    Domain domain_;

    ParticleFields particles_;
    label removed_ = 0;   // fluid particles removed so far
    label outflow_ = 0;   // of these, through the domain's open faces
    bool havePrevious_ = false;
    bool haveMeanPressure_ = false;  // the pMean field holds a mean (else the first solve starts it)
    scalar meanPressureStart_ = 0;   // when the mean started (kept in uniform/time for restarts)
    int failuresInRow_ = 0;
    int failures_ = 0;

    // Per-step work arrays (sized with the particles).
    Vector bodyForce_ = Vector::Zero();  // of the step, at its mid-point
    std::vector<Vector> wallAccelerations_;  // a_wall of moving walls' particles; empty when none move
    std::vector<std::uint8_t> freeSurface_, minimumMask_, gradientMask_;
    std::vector<scalar> nCurrent_, nStar_, compensation_, velocityDivergence_;
    std::vector<Vector> startPositions_, acceleration_, pressureGradient_;
    PressureSystem system_;
    DenseVector solution_;
    std::optional<NeighbourList> compactedList_;  // the list after particles were removed
    std::size_t freeSurfaceCount_ = 0;
    SolveResult lastSolve_;

    StageTimers timers_;
};

} // namespace mps::numerics
