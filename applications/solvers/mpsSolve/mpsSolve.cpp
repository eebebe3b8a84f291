// Description
//     mpsSolve: incompressible free-surface flow by the Moving Particle Semi-implicit
//     method with the modifications of Sun, Djidjeli, Xing, Cheng & Javed (Neumann wall
//     condition, error-compensating source, particle shifting, collision handling,
//     covered-circle free surface). Reads system/controlDict, system/mpsSchemes,
//     system/mpsSolution, constant/lattice, constant/g, constant/physicalProperties,
//     constant/mpsModels and the start time folder; writes time folders. See docs/solver.md.
//
// Usage
//     mpsSolve -case DIR [-threads N]

#include "core/Application.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/solver/MpsSolver.hpp"
#include "numerics/solver/Threads.hpp"
#include "post/PostFunctionObjects.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    mps::Application app("mpsSolve", "Solves incompressible free-surface flow with the MPS method");
    mps::numerics::addThreadsOption(app);
    return app.run(argc, argv, [](const mps::Arguments& args) {
        mps::numerics::configureThreads(args);  // the solver's log says how many
        // The solver's own function objects and the samplers of libs/post.
        const mps::numerics::FunctionObjectTypes functionObjects(
            "function object type", mps::numerics::solverFunctionObjects(), mps::post::postFunctionObjects());
        mps::numerics::MpsSolver solver(args.simulationCase(), functionObjects, std::cout);
        solver.run();
    });
}
