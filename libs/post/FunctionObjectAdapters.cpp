#include "post/FunctionObjectAdapters.hpp"

namespace mps {

PostFunctionObject::PostFunctionObject(std::unique_ptr<PostFunction> function)
    : FunctionObject(function->name()), function_(std::move(function))
{
}

void PostFunctionObject::execute(const SolverState& state)
{
    if (function_->due({state.time, state.step, state.deltaT})) {
        function_->write(state.time, state.particles);
    }
}

void PostFunctionObject::write(const SolverState& state)
{
    if (function_->atWriteTimes()) {
        function_->write(state.time, state.particles);
    }
}

void registerPostProcessingFunctionObjects(FunctionObjectRegistry& registry)
{
    for (const auto& type : postFunctionTypes()) {
        registry.add(type, [](const FunctionObjectSetup& setup) -> std::unique_ptr<FunctionObject> {
            const auto context = makePostContext(setup.simulationCase, setup.startTimeName);
            return std::make_unique<PostFunctionObject>(newPostFunction(setup.name, setup.dict, context));
        });
    }
}

} // namespace mps
