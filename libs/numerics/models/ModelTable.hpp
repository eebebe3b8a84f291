#pragma once
// Description
//     The models a case lists in constant/mpsModels, constructed in the listed order from
//     the built-in table (gravity, laminarViscosity, collision, shifting,
//     frameAcceleration, rigidBodies). An unknown name is fatal and lists the valid ones;
//     a model that is not listed is never constructed. Each model reads its `<name>Coeffs` dictionary
//     (and any constant/ file it needs, e.g. constant/g for gravity).
//
// Usage (constant/mpsModels)
//     models          (gravity shifting collision);
//     collisionCoeffs { rmin 0.3; }    // in l0
//     shiftingCoeffs  { r0 0.99; }     // in l0

#include "core/Case.hpp"
#include "core/Selector.hpp"
#include "numerics/operators/KernelConstants.hpp"
#include "numerics/models/Model.hpp"

#include <memory>
#include <string>
#include <vector>

namespace mps::numerics {

struct ModelSetup {
    const Case& simulationCase;
    const Dictionary& coeffs;  // <name>Coeffs, empty when absent
    const KernelConstants& kernel;
};

class ModelTable {
public:
    // Reads constant/mpsModels and constructs the listed models.
    ModelTable(const Case& simulationCase, const KernelConstants& kernel);

    using Constructor = Factory<Model, const ModelSetup&>;
    static const Selector<Constructor::Function>& types();  // the built-in models

    const std::vector<std::unique_ptr<Model>>& models() const { return models_; }
    // The models joining a stage, in listed order.
    const std::vector<Model*>& at(Stage stage) const;
    bool has(const std::string& modelName) const;
    Vector bodyForce(scalar time) const;

private:
    std::vector<std::unique_ptr<Model>> models_;
    std::vector<std::vector<Model*>> byStage_;
};

} // namespace mps::numerics
