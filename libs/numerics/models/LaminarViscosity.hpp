#pragma once
// Description
//     Newtonian viscous stress for incompressible flow, nu lap(u), with the MPS Laplacian
//     (radius reLaplacian) over fluid and wall neighbours, added explicitly in the
//     prediction u* = u^n + dt (f + nu lap u^n). The paper's cases are inviscid; list the
//     model only when viscosity matters (e.g. slow flows, low Reynolds numbers).
//
//     When the case has moving bodies (rigidBodies), it also keeps the reaction of the
//     viscous force on every wall particle, the particle field `wallViscousForce` (N, per
//     unit depth in 2D), which the bodies add to the pressure's force; each fluid-wall pair's
//     force and its reaction cancel, so the fluid and the walls exchange momentum exactly.
//
// Usage
//     constant/mpsModels:          models (gravity laminarViscosity);
//     constant/physicalProperties: rho 1000; nu 1e-6;

#include "numerics/models/ModelTable.hpp"

namespace mps::numerics {

class LaminarViscosity final : public Model {
public:
    explicit LaminarViscosity(const ModelSetup& setup);

    std::string name() const override { return "laminarViscosity"; }
    std::vector<Stage> stages() const override { return {Stage::explicitForces}; }
    void addAcceleration(StepContext& context, std::span<Vector> acceleration) override;

private:
    scalar nu_;
    std::vector<Vector> laplacianU_;
    std::vector<std::uint8_t> neighbourMask_;
    std::vector<std::uint8_t> targetMask_;
    bool wallForces_ = false;  // the case has bodies: keep the wall particles' reaction
};

} // namespace mps::numerics
