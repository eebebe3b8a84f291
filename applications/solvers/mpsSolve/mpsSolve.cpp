// Description
//     mpsSolve: incompressible free-surface flow by the Moving Particle Semi-implicit
//     method with the modifications of Sun, Djidjeli, Xing, Cheng & Javed (Neumann wall
//     condition, error-compensating source, particle shifting, collision handling,
//     covered-circle free surface). Reads system/controlDict, system/mpsSchemes,
//     system/mpsSolution, constant/lattice, constant/g, constant/physicalProperties,
//     constant/mpsModels and the start time folder; writes time folders. See docs/solver.md.
//     With -parallel it runs on the processes mpirun starts, each on a subdomain of
//     system/decomposeParDict (docs/parallel.md); the time folders are the same.
//
// Usage
//     mpsSolve -case DIR [-threads N]
//     mpirun -np 2 mpsSolve -case DIR -parallel

#include "core/Application.hpp"
#include "numerics/functionObjects/FunctionObject.hpp"
#include "numerics/solver/MpsSolver.hpp"
#include "numerics/solver/Threads.hpp"
#include "parallel/Communicator.hpp"
#include "post/PostFunctionObjects.hpp"

#include <iostream>

int main(int argc, char* argv[])
{
    using mps::parallel::Communicator;
    mps::Application app("mpsSolve", "Solves incompressible free-surface flow with the MPS method");
    mps::numerics::addThreadsOption(app);
    app.addParallelOption({[] { return Communicator::world().master(); },
                           [] {
                               if (Communicator::available()) {
                                   Communicator::world().abort(1);
                               }
                           }});
    return app.run(argc, argv, [](const mps::Arguments& args) {
        const Communicator* processes = args.has("parallel") ? &Communicator::world() : nullptr;
        // The solver's log says how many.
        mps::numerics::configureThreads(args, processes ? processes->localSize() : 1);
        // The solver's own function objects and the samplers of libs/post.
        const mps::numerics::FunctionObjectTypes functionObjects(
            "function object type", mps::numerics::solverFunctionObjects(), mps::post::postFunctionObjects());
        mps::numerics::MpsSolver solver(args.simulationCase(), functionObjects, std::cout, processes);
        solver.run();
    });
}
