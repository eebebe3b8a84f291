#include "numerics/models/RigidBodies.hpp"

#include "core/Selector.hpp"
#include "parallel/ParticleRows.hpp"

#include <algorithm>
#include <cmath>

namespace mps::numerics {

namespace {

constexpr auto fluid = static_cast<label>(ParticleType::fluid);

} // namespace

RigidBodies::RigidBodies(const ModelSetup& setup) : lattice_(CaseLattice::read(setup.simulationCase))
{
    const auto& shapeNames = lattice_.shapes;
    bodyOfShape_.assign(shapeNames.size(), -1);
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
            const auto found = std::find(shapeNames.begin(), shapeNames.end(), shape);
            if (found == shapeNames.end()) {
                std::string names;
                for (const auto& name : shapeNames) {
                    names += " " + name;
                }
                throw dict.error("shapes", "no shape '" + shape + "' in constant/lattice; its shapes are" + names);
            }
            int& owner = bodyOfShape_[static_cast<std::size_t>(found - shapeNames.begin())];
            if (owner >= 0) {
                throw dict.error("shapes", "shape '" + shape + "' already moves with body '" +
                                               bodies_[static_cast<std::size_t>(owner)].name + "'");
            }
            owner = index;
        }
        Dictionary motion = dict;
        motion.remove("shapes");
        Body body{entry.keyword(), nullptr, std::nullopt, {}};
        // Moved by the water, or by one of the prescribed motions.
        static const Selector<bool> floats("body motion", {{"floating", true}, {"sinusoidal", false}, {"table", false}});
        if (floats.select(motion, "motion")) {
            body.floating.emplace(motion, setup.kernel.dimension, setup.kernel.l0);
        } else {
            body.motion = PrescribedMotion::New(motion, setup.simulationCase, setup.kernel.dimension);
        }
        bodies_.push_back(std::move(body));
    }
}

template <class Visit> void RigidBodies::forEachBodyParticle(ParticleFields& particles, Visit visit) const
{
    const auto& types = particles.type();
    const auto& shapes = particles.get<label>(shapeField);
    const auto& reference = particles.get<Vector>(referenceField);
    auto& x = particles.position();
    auto& u = particles.U();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const int b = bodyOf(types[i], shapes[i]);
        if (b >= 0) {
            visit(i, static_cast<std::size_t>(b), reference[i], x[i], u[i]);
        }
    }
}

int RigidBodies::bodyOf(label type, label shape) const
{
    if (type == fluid || shape < 0 || static_cast<std::size_t>(shape) >= bodyOfShape_.size()) {
        return -1;
    }
    return bodyOfShape_[static_cast<std::size_t>(shape)];
}

std::int64_t RigidBodies::cellKey(const Vector& reference, const Eigen::Vector3i& offset) const
{
    // Sites sit at origin + (i + 1/2) l0; 21 bits an axis.
    std::int64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const auto i = std::lround((reference[axis] - lattice_.origin[axis]) / lattice_.l0 - 0.5) + offset[axis];
        key = (key << 21) | ((i + (1 << 20)) & ((1 << 21) - 1));
    }
    return key;
}

void RigidBodies::setReferencePositions(const StepContext& context)
{
    ParticleFields& particles = context.particles;
    const scalar startTime = context.time;
    if (!particles.has(shapeField)) {
        throw Error("rigidBodies finds its bodies by the particles' 'shape' field, which mpsGenerate writes; "
                    "the start's time folder has none");
    }
    const auto& types = particles.type();
    const auto& shapes = particles.get<label>(shapeField);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const int b = bodyOf(static_cast<label>(ParticleType::wall), shapes[i]);  // as if it were wall
        if (types[i] == fluid && b >= 0) {
            throw Error("shape '" + lattice_.shapes[static_cast<std::size_t>(shapes[i])] + "' of body '" +
                        bodies_[static_cast<std::size_t>(b)].name + "' holds fluid particles (particle " +
                        std::to_string(i) + "); only wall shapes (role wall) move as bodies");
        }
    }
    if (!particles.has(referenceField)) {
        std::vector<RigidMotionState> start;
        for (const auto& body : bodies_) {
            start.push_back(body.motion ? body.motion->at(startTime) : RigidMotionState{});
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
    // Every body's particles, of all processes in a parallel run: its mass and its surface
    // are the whole body's.
    const auto& reference = particles.get<Vector>(referenceField);
    std::vector<std::vector<Vector>> members(bodies_.size());
    for (std::size_t i = 0; i < context.ownedCount(); ++i) {
        const int b = bodyOf(types[i], shapes[i]);
        if (b >= 0) {
            members[static_cast<std::size_t>(b)].push_back(reference[i]);
        }
    }
    if (context.processes) {
        for (auto& body : members) {
            body = parallel::joined<Vector>(context.processes->allGather(parallel::bytesOf(std::span<const Vector>(body))));
        }
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        for (const Vector& r : members[b]) {
            bodies_[b].cells.insert(cellKey(r, Eigen::Vector3i::Zero()));
        }
    }
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        if (members[b].empty()) {
            throw Error("body '" + bodies_[b].name + "' has no particles: its shapes hold no wall or dummy particle");
        }
        if (bodies_[b].floating) {
            bodies_[b].floating->setReference(members[b]);
        }
    }
}

void RigidBodies::move(StepContext& context, std::span<Vector> wallAcceleration)
{
    ParticleFields& particles = context.particles;
    if (!referenceChecked_) {
        setReferencePositions(context);
        referenceChecked_ = true;
    }
    std::vector<RigidMotionState> prescribed(bodies_.size());
    std::vector<RigidBodyState> predicted(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        if (bodies_[b].motion) {
            prescribed[b] = bodies_[b].motion->at(context.time + context.deltaT);
        } else {
            predicted[b] = bodies_[b].floating->predicted(context.deltaT);
        }
    }
    forEachBodyParticle(particles, [&](std::size_t i, std::size_t b, const Vector& reference, Vector& x, Vector& u) {
        if (bodies_[b].motion) {
            x = prescribed[b].position(reference);
            u = prescribed[b].velocityAt(x);
            wallAcceleration[i] = prescribed[b].accelerationAt(x);
        } else {
            const FloatingBody& body = *bodies_[b].floating;
            x = body.position(predicted[b], reference);
            u = body.velocityAt(predicted[b], x);
            wallAcceleration[i] = body.accelerationAt(predicted[b], x);  // the last step's
        }
    });
}

void RigidBodies::pressureForce(const Body& body, const Vector& centre, const Eigen::Matrix3d& rotation,
                                const StepContext& context, const Vector& bodyForce,
                                std::span<const Vector> wallAcceleration, Vector& force, Vector& moment) const
{
    const ParticleFields& particles = context.particles;
    const NeighbourList& list = context.neighbours;
    const int dimension = lattice_.dimension;
    const scalar l0 = lattice_.l0;
    const scalar area = std::pow(l0, dimension - 1);
    const scalar reach = context.kernel.reNumberDensity;
    const auto& types = particles.type();
    const auto& shapes = particles.get<label>(shapeField);
    const auto& reference = particles.get<Vector>(referenceField);
    const auto& x = particles.position();
    const auto& p = particles.p();
    force.setZero();
    moment.setZero();
    const int self = static_cast<int>(&body - bodies_.data());
    for (std::size_t i = 0; i < context.ownedCount(); ++i) {
        if (bodyOf(types[i], shapes[i]) != self || p[i] == 0) {
            continue;  // another body's, or dry
        }
        for (int axis = 0; axis < dimension; ++axis) {
            for (const int side : {-1, 1}) {
                Eigen::Vector3i offset = Eigen::Vector3i::Zero();
                offset[axis] = side;
                if (body.cells.count(cellKey(reference[i], offset))) {
                    continue;  // inside the body
                }
                // Wetted only with water beyond the face: not the side of a piston that
                // slides on the bed, nor the back of a thin wall the water reaches round.
                const Vector normal = side * rotation.col(axis);  // outward
                bool wet = false;
                for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1] && !wet; ++k) {
                    const std::size_t j = list.indices[k];
                    const Vector d = x[j] - x[i];
                    wet = types[j] == fluid && d.norm() < reach && d.dot(normal) > 0.5 * l0;
                }
                if (!wet) {
                    continue;
                }
                const Vector toFace = 0.5 * l0 * normal;
                const scalar pFace = p[i] + context.rho * (bodyForce - wallAcceleration[i]).dot(toFace);
                const Vector faceForce = -pFace * area * normal;
                force += faceForce;
                moment += (x[i] + toFace - centre).cross(faceForce);
            }
        }
    }
}

void RigidBodies::addViscousForce(const Body& body, const Vector& centre, const StepContext& context,
                                  Vector& force, Vector& moment) const
{
    const ParticleFields& particles = context.particles;
    if (!particles.has(viscousForceField)) {
        return;  // no laminarViscosity
    }
    const auto& viscous = particles.get<Vector>(viscousForceField);
    const auto& types = particles.type();
    const auto& shapes = particles.get<label>(shapeField);
    const auto& x = particles.position();
    const int self = static_cast<int>(&body - bodies_.data());
    for (std::size_t i = 0; i < context.ownedCount(); ++i) {
        if (bodyOf(types[i], shapes[i]) == self) {
            force += viscous[i];
            moment += (x[i] - centre).cross(viscous[i]);
        }
    }
}

void RigidBodies::respond(StepContext& context, const Vector& bodyForce, std::span<const Vector> wallAcceleration)
{
    ParticleFields& particles = context.particles;
    bool floating = false;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        Body& body = bodies_[b];
        if (body.floating) {
            floating = true;
            const RigidBodyState at = body.floating->predicted(context.deltaT);
            pressureForce(body, at.centre, at.orientation.toRotationMatrix(), context, bodyForce, wallAcceleration,
                          body.force, body.moment);
            addViscousForce(body, at.centre, context, body.force, body.moment);
        } else {
            const RigidMotionState at = body.motion->at(context.time + context.deltaT);
            pressureForce(body, at.origin + at.displacement, at.rotation, context, bodyForce, wallAcceleration,
                          body.force, body.moment);
            addViscousForce(body, at.origin + at.displacement, context, body.force, body.moment);
        }
    }
    if (context.processes) {
        // Each process summed its own particles: the body's force is the sum over all.
        std::vector<double> sums;
        for (const Body& body : bodies_) {
            sums.insert(sums.end(), body.force.data(), body.force.data() + 3);
            sums.insert(sums.end(), body.moment.data(), body.moment.data() + 3);
        }
        context.processes->sum(sums);
        for (std::size_t b = 0; b < bodies_.size(); ++b) {
            bodies_[b].force = Vector(sums[6 * b], sums[6 * b + 1], sums[6 * b + 2]);
            bodies_[b].moment = Vector(sums[6 * b + 3], sums[6 * b + 4], sums[6 * b + 5]);
        }
    }
    if (!floating) {
        return;
    }
    for (Body& body : bodies_) {
        if (body.floating) {
            body.floating->advance(body.force, body.moment, bodyForce, context.rho, context.deltaT);
        }
    }
    forEachBodyParticle(particles, [&](std::size_t, std::size_t b, const Vector& reference, Vector& x, Vector& u) {
        if (const auto& body = bodies_[b].floating) {
            x = body->position(body->state(), reference);
            u = body->velocityAt(body->state(), x);
        }
    });
}

RigidBodies::Pose RigidBodies::pose(std::size_t b, scalar time) const
{
    const Body& body = bodies_[b];
    if (body.floating) {
        const RigidBodyState& state = body.floating->state();
        const Eigen::AngleAxisd turn(state.orientation);
        return {state.centre, turn.angle() * turn.axis(), state.velocity, state.angularVelocity};
    }
    const RigidMotionState state = body.motion->at(time);
    const Eigen::AngleAxisd turn(state.rotation);
    return {state.origin + state.displacement, turn.angle() * turn.axis(), state.velocity, state.angularVelocity};
}

Vector RigidBodies::place(std::size_t b, const Vector& reference, scalar time) const
{
    const Body& body = bodies_[b];
    return body.floating ? body.floating->position(body.floating->state(), reference)
                         : body.motion->at(time).position(reference);
}

int RigidBodies::find(const std::string& bodyName) const
{
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        if (bodies_[b].name == bodyName) {
            return static_cast<int>(b);
        }
    }
    return -1;
}

const RigidBodies* RigidBodies::of(const ModelTable* models)
{
    if (models) {
        for (const auto& model : models->models()) {
            if (const auto* bodies = dynamic_cast<const RigidBodies*>(model.get())) {
                return bodies;
            }
        }
    }
    return nullptr;
}

std::vector<std::string> RigidBodies::declaredBodies(const Case& simulationCase)
{
    const Dictionary models = simulationCase.readConstant("mpsModels");
    const auto listed = models.get<std::vector<std::string>>("models");
    std::vector<std::string> names;
    const Dictionary* coeffs = models.findDict("rigidBodiesCoeffs");
    if (coeffs && std::find(listed.begin(), listed.end(), "rigidBodies") != listed.end()) {
        for (const auto& entry : coeffs->entries()) {
            names.push_back(entry.keyword());
        }
    }
    return names;
}

void RigidBodies::writeState(Dictionary& dict) const
{
    for (const auto& body : bodies_) {
        if (body.floating) {
            body.floating->writeState(dict.setDict(body.name));
        }
    }
}

void RigidBodies::readState(const Dictionary& dict)
{
    for (auto& body : bodies_) {
        if (const Dictionary* state = body.floating ? dict.findDict(body.name) : nullptr) {
            body.floating->readState(*state);
        }
    }
}

} // namespace mps::numerics
