#include "numerics/models/ModelTable.hpp"

#include "numerics/models/Collision.hpp"
#include "numerics/models/FrameAcceleration.hpp"
#include "numerics/models/Gravity.hpp"
#include "numerics/models/LaminarViscosity.hpp"
#include "numerics/models/RigidBodies.hpp"
#include "numerics/models/Shifting.hpp"

#include <algorithm>

namespace mps::numerics {

namespace {

constexpr int stageCount = 5;

} // namespace

const char* name(Stage stage)
{
    switch (stage) {
    case Stage::collision: return "collision";
    case Stage::bodyForce: return "bodyForce";
    case Stage::explicitForces: return "explicit";
    case Stage::shifting: return "shifting";
    case Stage::motion: return "motion";
    }
    return "?";
}

const Selector<ModelTable::Constructor::Function>& ModelTable::types()
{
    // A new model is one line here.
    static const Selector<Constructor::Function> table("model", {
        {"gravity", Constructor::of<Gravity>},
        {"laminarViscosity", Constructor::of<LaminarViscosity>},
        {"collision", Constructor::of<Collision>},
        {"shifting", Constructor::of<Shifting>},
        {"frameAcceleration", Constructor::of<FrameAcceleration>},
        {"rigidBodies", Constructor::of<RigidBodies>},
    });
    return table;
}

ModelTable::ModelTable(const Case& simulationCase, const KernelConstants& kernel)
    : byStage_(stageCount)
{
    const Dictionary dict = simulationCase.readConstant("mpsModels");
    std::vector<std::string> validKeywords{"models"};
    for (const auto& modelName : types().names()) {
        validKeywords.push_back(modelName + "Coeffs");
    }
    dict.checkKeywords(validKeywords);
    const auto constructors = types().selectEach(dict, "models");
    const auto listed = dict.get<std::vector<std::string>>("models");
    for (std::size_t k = 0; k < listed.size(); ++k) {
        if (has(listed[k])) {
            throw dict.error("models", "model '" + listed[k] + "' is listed twice");
        }
        const Dictionary empty(dict.name() + "." + listed[k] + "Coeffs", dict.where());
        const Dictionary* coeffs = dict.findDict(listed[k] + "Coeffs");
        models_.push_back(constructors[k](ModelSetup{simulationCase, coeffs ? *coeffs : empty, kernel}));
        for (const Stage stage : models_.back()->stages()) {
            byStage_[static_cast<int>(stage)].push_back(models_.back().get());
        }
    }
}

const std::vector<Model*>& ModelTable::at(Stage stage) const
{
    return byStage_[static_cast<int>(stage)];
}

bool ModelTable::has(const std::string& modelName) const
{
    return std::any_of(models_.begin(), models_.end(),
                       [&](const auto& model) { return model->name() == modelName; });
}

Vector ModelTable::bodyForce(scalar time) const
{
    Vector force = Vector::Zero();
    for (const Model* model : at(Stage::bodyForce)) {
        force += model->bodyForce(time);
    }
    return force;
}

} // namespace mps::numerics
