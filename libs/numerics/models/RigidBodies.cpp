#include "numerics/models/RigidBodies.hpp"

#include "core/CaseLattice.hpp"

#include <algorithm>

namespace mps::numerics {

namespace {

const std::string referenceField = "position0";
const std::string shapeField = "shape";
constexpr auto fluid = static_cast<label>(ParticleType::fluid);

} // namespace

RigidBodies::RigidBodies(const ModelSetup& setup)
{
    const CaseLattice lattice = CaseLattice::read(setup.simulationCase);
    shapeNames_ = lattice.shapes;
    bodyOfShape_.assign(shapeNames_.size(), -1);
    if (setup.coeffs.empty()) {
        throw Error("rigidBodies needs a sub-dictionary per body in rigidBodiesCoeffs", setup.coeffs.where());
    }
    for (const auto& entry : setup.coeffs.entries()) {
        if (!entry.isDict()) {
            throw setup.coeffs.error(entry.keyword(), "expected a sub-dictionary for body '" + entry.keyword() + "'");
        }
        const Dictionary& dict = entry.dict();
        const int index = static_cast<int>(bodies_.size());
        for (const auto& shape : dict.get<std::vector<std::string>>("shapes")) {
            const auto found = std::find(shapeNames_.begin(), shapeNames_.end(), shape);
            if (found == shapeNames_.end()) {
                std::string names;
                for (const auto& name : shapeNames_) {
                    names += " " + name;
                }
                throw dict.error("shapes", "no shape '" + shape + "' in constant/lattice; its shapes are" + names);
            }
            int& owner = bodyOfShape_[static_cast<std::size_t>(found - shapeNames_.begin())];
            if (owner >= 0) {
                throw dict.error("shapes", "shape '" + shape + "' already moves with body '" +
                                               bodies_[static_cast<std::size_t>(owner)].name + "'");
            }
            owner = index;
        }
        Dictionary motion = dict;
        motion.remove("shapes");
        bodies_.push_back(Body{entry.keyword(), PrescribedMotion::New(motion, setup.simulationCase,
                                                                      setup.kernel.dimension)});
    }
}

int RigidBodies::bodyOf(label type, label shape) const
{
    if (type == fluid || shape < 0 || static_cast<std::size_t>(shape) >= bodyOfShape_.size()) {
        return -1;
    }
    return bodyOfShape_[static_cast<std::size_t>(shape)];
}

void RigidBodies::setReferencePositions(ParticleFields& particles, scalar startTime) const
{
    if (!particles.has(shapeField)) {
        throw Error("rigidBodies finds its bodies by the particles' 'shape' field, which mpsGenerate writes; "
                    "the start's time folder has none");
    }
    const auto& types = particles.type();
    const auto& shapes = particles.get<label>(shapeField);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const label s = shapes[i];
        if (types[i] == fluid && s >= 0 && static_cast<std::size_t>(s) < bodyOfShape_.size() &&
            bodyOfShape_[static_cast<std::size_t>(s)] >= 0) {
            throw Error("shape '" + shapeNames_[static_cast<std::size_t>(s)] + "' of body '" +
                        bodies_[static_cast<std::size_t>(bodyOfShape_[static_cast<std::size_t>(s)])].name +
                        "' holds fluid particles (particle " + std::to_string(i) +
                        "); only wall shapes (role wall) move as bodies");
        }
    }
    if (particles.has(referenceField)) {
        return;
    }
    std::vector<RigidMotionState> start;
    for (const auto& body : bodies_) {
        start.push_back(body.motion->at(startTime));
    }
    const auto& x = particles.position();
    auto& reference = particles.add<Vector>(referenceField);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const int b = bodyOf(types[i], shapes[i]);
        if (b >= 0) {
            reference[i] = start[static_cast<std::size_t>(b)].reference(x[i]);
        }
    }
}

void RigidBodies::move(StepContext& context, std::span<Vector> wallAcceleration)
{
    ParticleFields& particles = context.particles;
    if (!referenceChecked_) {
        setReferencePositions(particles, context.time);
        referenceChecked_ = true;
    }
    std::vector<RigidMotionState> end;
    for (const auto& body : bodies_) {
        end.push_back(body.motion->at(context.time + context.deltaT));
    }
    const auto& types = particles.type();
    const auto& shapes = particles.get<label>(shapeField);
    const auto& reference = particles.get<Vector>(referenceField);
    auto& x = particles.position();
    auto& u = particles.U();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const int b = bodyOf(types[i], shapes[i]);
        if (b < 0) {
            continue;
        }
        const RigidMotionState& state = end[static_cast<std::size_t>(b)];
        x[i] = state.position(reference[i]);
        u[i] = state.velocityAt(x[i]);
        wallAcceleration[i] = state.accelerationAt(x[i]);
    }
}

} // namespace mps::numerics
