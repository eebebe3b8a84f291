#include "numerics/solver/MpsSolver.hpp"

#include "core/Application.hpp"
#include "core/TimeFolder.hpp"
#include "core/VectorText.hpp"
#include "numerics/freeSurface/FreeSurface.hpp"
#include "numerics/operators/Operators.hpp"
#include "numerics/pressure/DensityErrorCompensation.hpp"
#include "numerics/projection/Correction.hpp"
#include "numerics/projection/Prediction.hpp"
#include "numerics/solver/ApproachSpeed.hpp"
#include "numerics/solver/Threads.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <sstream>

namespace mps::numerics {

namespace {

constexpr auto fluid = static_cast<label>(ParticleType::fluid);
constexpr auto wall = static_cast<label>(ParticleType::wall);
constexpr auto dummy = static_cast<label>(ParticleType::dummy);
const std::string previousDensityField = "nPrevious";
const std::string meanPressureField = "pMean";
const std::string freeSurfaceField = "freeSurface";

std::string seconds(scalar s)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3g s", s);
    return text;
}

// The list without the removed particles, indices renumbered.
NeighbourList compacted(const NeighbourList& list, const std::vector<bool>& remove)
{
    std::vector<std::int64_t> newIndex(remove.size(), -1);
    std::uint32_t next = 0;
    for (std::size_t i = 0; i < remove.size(); ++i) {
        if (!remove[i]) {
            newIndex[i] = next++;
        }
    }
    NeighbourList result;
    result.offsets.push_back(0);
    for (std::size_t i = 0; i < remove.size(); ++i) {
        if (remove[i]) {
            continue;
        }
        for (std::size_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
            if (newIndex[list.indices[k]] >= 0) {
                result.indices.push_back(static_cast<std::uint32_t>(newIndex[list.indices[k]]));
                result.distances.push_back(list.distances[k]);
            }
        }
        result.offsets.push_back(result.indices.size());
    }
    return result;
}

// A progress line at every tenth of the run's simulated time, with the wall time elapsed
// and an estimate of what remains.
class ProgressLog {
public:
    void report(std::ostream& log, const Time& runTime)
    {
        const scalar done = runTime.fractionDone();
        if (static_cast<int>(done * 10) <= shown_) {
            return;
        }
        shown_ = static_cast<int>(done * 10);
        log << "Progress " << static_cast<int>(std::round(100 * done)) << "%: step " << runTime.timeIndex()
            << ", time " << runTime.value() << ", elapsed " << seconds(elapsed()) << ", ETA "
            << seconds(done > 0 ? elapsed() * (1 - done) / done : 0) << std::endl;
    }
    scalar elapsed() const
    {
        return std::chrono::duration<scalar>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    int shown_ = 0;
};

template <class T> void eraseRemoved(std::vector<T>& values, const std::vector<bool>& remove)
{
    std::size_t next = 0;
    for (std::size_t i = 0; i < remove.size(); ++i) {
        if (!remove[i]) {
            values[next++] = values[i];
        }
    }
    values.resize(next);
}

} // namespace

MpsSolver::MpsSolver(Case simulationCase, const FunctionObjectTypes& functionObjectTypes, std::ostream& log,
                     const parallel::Communicator* processes)
    : case_(std::move(simulationCase)),
      log_(log),
      runTime_(case_, ControlDict::read(case_)),
      lattice_(CaseLattice::read(case_)),
      schemes_(MpsSchemes::read(case_.readSystem("mpsSchemes"))),
      kernel_(KernelConstants::make(lattice_.dimension, lattice_.l0, schemes_.radii)),
      threads_(configureThreads()),
      walls_(schemes_.wallBoundary({lattice_.l0, schemes_.divergenceSource}))
{
    const Dictionary properties = case_.readConstant("physicalProperties");
    rho_ = properties.get<scalar>("rho");
    if (!(rho_ > 0)) {
        throw properties.error("rho", "density rho must be positive");
    }
    const Dictionary solution = case_.readSystem("mpsSolution");
    const Dictionary& pressure = solution.subDict("pressure");
    pressureSettings_ = PressureSolverSettings::read(pressure);
    pressureSolver_ = PressureSolver::New(pressure, pressureSettings_, walls_->symmetricMatrix(), processes != nullptr);
    if (pressureSolver_->needsSymmetricMatrix() && !walls_->symmetricMatrix()) {
        throw pressure.error("solver", "pressure solver " + pressureSolver_->description() +
                                           " needs a symmetric matrix, but the Neumann walls substituted into the "
                                           "fluid rows make it non-symmetric; use BiCGSTAB, UMFPACK or KLU, or "
                                           "'wallBoundary dummyParticles;' in system/mpsSchemes");
    }
    models_ = std::make_unique<ModelTable>(case_, kernel_);
    domain_ = schemes_.domain ? *schemes_.domain : Domain::around(lattice_);

    readStartState();
    if (schemes_.domain) {
        checkDomainHoldsFluid();
    }
    runaway_ = RunawayLimits::read(solution, defaultMaxSpeed_);

    NeighbourSearchSettings searchSettings;
    searchSettings.dimension = lattice_.dimension;
    searchSettings.l0 = lattice_.l0;
    searchSettings.radius = kernel_.maxRadius();
    searchSettings.skin = schemes_.skin * lattice_.l0;
    search_ = schemes_.neighbourSearch(searchSettings);

    if (processes) {
        if (!pressureSolver_->distributed()) {
            throw pressure.error("solver", "pressure solver " + pressureSolver_->description() +
                                               " runs on one process; with -parallel use 'solver PETSc;' (the "
                                               "default there)");
        }
        // The halo reaches past the support radius by the search's skin, and by at least l0
        // for what the particles move in a step (check() makes sure they do not move more).
        // A Neumann wall takes its pressure from its nearest fluid particle and its normal
        // from its own neighbours: the copies the own rows see need their whole
        // neighbourhood too, so then the halo reaches twice the radius.
        const scalar reach = (walls_->symmetricMatrix() ? 1 : 2) * kernel_.maxRadius();
        parallel_ = std::make_unique<ParallelRun>(case_, *processes, lattice_.dimension, reach,
                                                  std::max(searchSettings.skin, lattice_.l0));
        parallel_->distribute(particles_, domain_.bounds);
    }
    // Only the master writes, so only it samples.
    if (!parallel_ || parallel_->comm().master()) {
        functionObjects_ = newFunctionObjects(runTime_.control().functions, functionObjectTypes, case_, lattice_,
                                              runTime_.startTimeName(), runTime_.control().writePrecision);
    }
    logSetup();
}

MpsSolver::~MpsSolver() = default;

// A domain that leaves out fluid of the start (a 2D domain given to a 3D case, say) would
// remove it in the first step and stop the run as blown up.
void MpsSolver::checkDomainHoldsFluid() const
{
    const auto& x = particles_.position();
    for (std::size_t i = 0; i < particles_.size(); ++i) {
        if (particles_.isFluid(i) && !domain_.contains(x[i], kernel_.dimension)) {
            std::ostringstream s;
            s << "the domain " << vectorText(domain_.bounds.min) << " to " << vectorText(domain_.bounds.max)
              << " leaves out fluid particle " << i << " at " << vectorText(x[i]) << " of time "
              << runTime_.startTimeName() << "; it must hold every fluid particle of the start, in all "
              << kernel_.dimension << " dimensions";
            throw case_.readSystem("mpsSchemes").subDict("domain").error("max", s.str());
        }
    }
}

void MpsSolver::readStartState()
{
    const std::string& start = runTime_.startTimeName();
    particles_ = readTimeFolder(case_, start);

    const auto& types = particles_.type();
    const std::string folder = (case_.timePath(start) / "type").string();
    for (std::size_t i = 0; i < types.size(); ++i) {
        if (types[i] != fluid && types[i] != wall && types[i] != dummy) {
            throw Error("particle " + std::to_string(i) + " has type " + std::to_string(types[i]) +
                            "; expected 0 (fluid), 1 (wall) or 2 (dummy)",
                        {folder, 0});
        }
    }
    if (std::none_of(types.begin(), types.end(), [](label t) { return t == fluid; })) {
        throw Error("no fluid particle (type 0) in time folder " + start, {folder, 0});
    }

    const Dictionary uniform = readUniformTime(case_, start);
    for (const auto& model : models_->models()) {
        if (const Dictionary* state = uniform.findDict(model->name())) {
            model->readState(*state);
        }
    }
    removed_ = uniform.getOrDefault<label>("removedParticles", 0);
    outflow_ = uniform.getOrDefault<label>("outflowParticles", 0);
    // From the state the run first started from, kept in every time folder: a restart from
    // a splash must not raise the limit, or it would keep particles the uninterrupted run removes.
    // 0 stands for no limit (infinity cannot be written).
    if (uniform.found("defaultMaxSpeed")) {
        const scalar kept = uniform.get<scalar>("defaultMaxSpeed");
        defaultMaxSpeed_ = kept > 0 ? kept : std::numeric_limits<scalar>::infinity();
    } else {
        defaultMaxSpeed_ = defaultMaxSpeed(models_->bodyForce(runTime_.value()),
                                           domain_.bounds.max - domain_.bounds.min, maxParticleSpeed());
    }

    particles_.add<label>(freeSurfaceField, 0);
    if (schemes_.densityErrorCompensation) {
        havePrevious_ = particles_.has(previousDensityField);
        particles_.add<scalar>(previousDensityField, 0);
    } else if (particles_.has(previousDensityField)) {
        particles_.erase(previousDensityField);
    }
    if (schemes_.compressibilityAgainstMean()) {
        haveMeanPressure_ = particles_.has(meanPressureField) && uniform.found("meanPressureStart");
        meanPressureStart_ = uniform.getOrDefault<scalar>("meanPressureStart", 0);
        particles_.add<scalar>(meanPressureField, 0);
    } else if (particles_.has(meanPressureField)) {
        particles_.erase(meanPressureField);
    }
}

void MpsSolver::logSetup()
{
    std::int64_t counts[3] = {0, 0, 0};
    for (const label t : particles_.type()) {
        ++counts[t];
    }
    std::ostringstream s;
    if (parallel_) {
        for (auto& count : counts) {
            count = parallel_->comm().sum(count);
        }
        const parallel::DecomposeSettings& d = parallel_->settings();
        s << "Processes: " << parallel_->comm().size() << ", decomposeParDict method "
          << (d.method == parallel::DecompositionMethod::simple ? "simple" : "recursiveBisection")
          << ", particles by process (";
        for (std::size_t r = 0; r < parallel_->counts().size(); ++r) {
            s << (r ? " " : "") << parallel_->counts()[r];
        }
        s << "), imbalance " << parallel_->imbalance() << ", halo width " << parallel_->haloWidth() / lattice_.l0
          << " l0\n";
    }
    s << "Starting from time " << runTime_.startTimeName() << " (step " << runTime_.timeIndex() << "): " << counts[0]
      << " fluid, " << counts[1] << " wall, " << counts[2] << " dummy particles\n";
    s << "Lattice: dimension " << kernel_.dimension << ", l0 " << kernel_.l0 << "\n";
    s << "Support radii (l0): numberDensity " << schemes_.radii.numberDensity << " (n0 "
      << kernel_.n0 << "), gradient " << schemes_.radii.gradient << ", laplacian "
      << schemes_.radii.laplacian << " (n0 " << kernel_.n0Laplacian << ", lambda/l0^2 "
      << kernel_.lambdaLaplacian / (kernel_.l0 * kernel_.l0) << ")\n";
    s << "Schemes: gradient " << gradientSchemes().nameOf(schemes_.gradient)
      << (schemes_.gradientCorrection ? " (corrective matrix)" : "") << ", freeSurface "
      << freeSurfaceSchemes().nameOf(schemes_.freeSurface.scheme);
    if (schemes_.freeSurface.neighbours > 0) {
        s << " (interior with " << schemes_.freeSurface.neighbours << " of a full neighbourhood)";
    }
    s << ", wallBoundary "
      << WallTreatment::types().nameOf(schemes_.wallBoundary)
      << ", densityErrorCompensation " << (schemes_.densityErrorCompensation ? "yes" : "no")
      << ", clampNegativePressure " << (schemes_.clampNegativePressure ? "yes" : "no")
      << ", source " << (schemes_.divergenceSource ? "divergence + density" : "density")
      << " (relaxation " << schemes_.sourceRelaxation << "), compressibility "
      << schemes_.compressibility;
    if (schemes_.compressibilityAgainstMean()) {
        s << " (on p minus its mean over " << schemes_.compressibilityMeanTime << " s)";
    }
    s << ", neighbourSearch " << NeighbourSearch::strategies().nameOf(schemes_.neighbourSearch) << "\n";
    s << "Threads: " << threads_ << "\n";
    const ControlDict& control = runTime_.control();
    if (control.adjustTimeStep) {
        s << "Time step: maxCo " << control.maxCo << " on "
          << (control.courantSpeed == ControlDict::CourantSpeed::approach
                  ? "the fastest particle or approach of two neighbours"
                  : "the fastest particle")
          << ", maxDeltaT " << control.maxDeltaT << "\n";
    } else {
        s << "Time step: fixed deltaT " << control.deltaT << "\n";
    }
    s << "Runaway limits: maxSpeed " << runaway_.maxSpeed << " m/s, maxLostFraction "
      << runaway_.maxLostFraction << "\n";
    s << "Pressure solver: " << pressureSolver_->description() << ", tolerance "
      << pressureSettings_.tolerance << ", maxIter " << pressureSettings_.maxIter << "\n";
    s << "Domain: " << vectorText(domain_.bounds.min) << " to " << vectorText(domain_.bounds.max) << "\n";
    s << "Active models:";
    if (models_->models().empty()) {
        s << " none";
    }
    for (const auto& model : models_->models()) {
        s << " " << model->name() << " (";
        const auto stages = model->stages();
        for (std::size_t k = 0; k < stages.size(); ++k) {
            s << (k ? ", " : "") << name(stages[k]);
        }
        s << ")";
    }
    s << "\nInactive models (not constructed):";
    for (const auto& modelName : ModelTable::types().names()) {
        if (!models_->has(modelName)) {
            s << " " << modelName;
        }
    }
    s << "\nFunction objects:";
    for (const auto& object : functionObjects_) {
        s << " " << object->name();
    }
    if (functionObjects_.empty()) {
        s << " none";
    }
    log_ << s.str() << "\n" << std::endl;
}

scalar MpsSolver::maxParticleSpeed() const
{
    scalar maxSpeed2 = 0;
    for (const Vector& u : particles_.U()) {
        maxSpeed2 = std::max(maxSpeed2, u.squaredNorm());
    }
    return std::sqrt(parallel_ ? parallel_->comm().max(maxSpeed2) : maxSpeed2);
}

scalar MpsSolver::courantSpeed() const
{
    const scalar speed = maxParticleSpeed();
    if (runTime_.control().courantSpeed == ControlDict::CourantSpeed::particle) {
        return speed;
    }
    // The list and the masks are those of the last step (or of run()'s start, or of
    // prepareStep()). With a halo every pair is seen by a process that owns one of the two.
    const scalar approach = maxApproachSpeed(currentNeighbours(), particles_.position(), particles_.U(),
                                             walls_->fluid(), kernel_.reNumberDensity);
    return std::max(speed, parallel_ ? parallel_->comm().max(approach) : approach);
}

const NeighbourList& MpsSolver::currentNeighbours() const
{
    return compactedList_ ? *compactedList_ : search_->neighbours();
}

StepContext MpsSolver::stepContext(const NeighbourList& neighbours)
{
    StepContext context{kernel_,           particles_,           neighbours, runTime_.oldValue(),
                        runTime_.deltaT(), runTime_.timeIndex(), rho_};
    if (parallel_) {
        context.processes = &parallel_->comm();
        context.owned = parallel_->owned();
    }
    return context;
}

void MpsSolver::startFromCurrentState()
{
    search_->rebuildAtNextUpdate();
    const ControlDict& control = runTime_.control();
    if (!parallel_ && control.adjustTimeStep && control.courantSpeed == ControlDict::CourantSpeed::approach) {
        // The approach speed needs the neighbours of the positions as they are now
        // (prepareStep() finds them in a parallel run, with the halo).
        search_->update(particles_.position());
        compactedList_.reset();
        walls_->updateMasks(particles_.type());
    }
}

void MpsSolver::prepareStep()
{
    if (!parallel_) {
        return;
    }
    const scalar before = parallel_->redistribute(particles_, runTime_.timeIndex() + 1);
    if (before >= 0) {
        log_ << "Rebalancing before step " << runTime_.timeIndex() + 1 << ": imbalance " << before << " -> "
             << parallel_->imbalance() << "\n";
    }
    // The list of the new particle set: the approach Courant number and the stages before
    // the predicted positions' search read it.
    search_->rebuildAtNextUpdate();
    {
        const auto scope = timers_.measure(TimedStage::neighbours);
        search_->update(particles_.position());
    }
    compactedList_.reset();
    walls_->updateMasks(particles_.type());
}

void MpsSolver::advance()
{
    compactedList_.reset();
    const std::size_t count = particles_.size();
    walls_->updateMasks(particles_.type());
    nCurrent_.resize(count);
    nStar_.resize(count);
    freeSurface_.resize(count);
    acceleration_.assign(count, Vector::Zero());
    pressureGradient_.resize(count);

    startOfStepForces();
    predict();
    findNeighbours();
    detectFreeSurface();
    assemblePressure();
    solvePressure();
    correct();
    shift();
    check();
}

void MpsSolver::startOfStepForces()
{
    const bool needed = schemes_.densityErrorCompensation || !models_->at(Stage::collision).empty() ||
                        !models_->at(Stage::explicitForces).empty();
    if (!needed) {
        return;
    }
    if (!parallel_) {  // a parallel run's prepareStep() found the neighbours of these positions
        const auto scope = timers_.measure(TimedStage::neighbours);
        search_->update(particles_.position());
    }
    {
        const auto scope = timers_.measure(TimedStage::numberDensity);
        numberDensity(search_->neighbours(), kernel_.reNumberDensity, walls_->numberDensity(), nCurrent_);
    }
    StepContext context = stepContext(search_->neighbours());
    if (!models_->at(Stage::collision).empty()) {
        const auto scope = timers_.measure(TimedStage::collision);
        for (Model* model : models_->at(Stage::collision)) {
            model->collide(context);
        }
        if (parallel_ && !models_->at(Stage::explicitForces).empty()) {
            parallel_->update(particles_, {"U"});
        }
    }
    if (!models_->at(Stage::explicitForces).empty()) {
        const auto scope = timers_.measure(TimedStage::prediction);
        for (Model* model : models_->at(Stage::explicitForces)) {
            model->addAcceleration(context, acceleration_);
        }
    }
}

void MpsSolver::predict()
{
    // Body forces at mid-step: second order for a time-dependent frame acceleration.
    bodyForce_ = models_->bodyForce(runTime_.oldValue() + 0.5 * runTime_.deltaT());
    const auto scope = timers_.measure(TimedStage::prediction);
    startPositions_.resize(particles_.size());
    numerics::predict(particles_, walls_->fluid(), runTime_.deltaT(), bodyForce_, acceleration_, startPositions_);
    if (parallel_) {
        parallel_->update(particles_, {"position", "U"});
    }
    if (models_->at(Stage::motion).empty()) {
        wallAccelerations_.clear();  // walls at rest
        return;
    }
    wallAccelerations_.assign(particles_.size(), Vector::Zero());
    StepContext context = stepContext(search_->neighbours());
    for (Model* model : models_->at(Stage::motion)) {
        model->move(context, wallAccelerations_);
    }
}

void MpsSolver::findNeighbours()
{
    {
        const auto scope = timers_.measure(TimedStage::neighbours);
        search_->update(particles_.position());
    }
    const auto scope = timers_.measure(TimedStage::numberDensity);
    numberDensity(search_->neighbours(), kernel_.reNumberDensity, walls_->numberDensity(), nStar_);
}

void MpsSolver::detectFreeSurface()
{
    const auto scope = timers_.measure(TimedStage::freeSurface);
    freeSurfaceCount_ = numerics::detectFreeSurface(schemes_.freeSurface, kernel_, search_->neighbours(),
                                                    particles_.position(), nStar_, walls_->surfaceCandidates(),
                                                    walls_->cover(), walls_->fluid(), freeSurface_);
    if (parallel_) {
        // A copy near the halo's outer edge misses neighbours: its owner's flag holds.
        parallel_->update(freeSurface_);
        const auto own = static_cast<std::ptrdiff_t>(parallel_->owned());
        freeSurfaceCount_ = static_cast<std::size_t>(parallel_->comm().sum(
            static_cast<std::int64_t>(std::count(freeSurface_.begin(), freeSurface_.begin() + own, 1))));
    }
}

void MpsSolver::assemblePressure()
{
    const auto scope = timers_.measure(TimedStage::assembly);
    const NeighbourList& list = search_->neighbours();
    const scalar dt = runTime_.deltaT();
    std::span<const scalar> compensation;
    if (schemes_.densityErrorCompensation) {
        auto& previous = particles_.get<scalar>(previousDensityField);
        if (!havePrevious_) {
            previous = nCurrent_;
            havePrevious_ = true;
        }
        compensation_.resize(particles_.size());
        densityErrorCompensation(nCurrent_, previous, kernel_.n0, rho_, dt, compensation_);
        compensation = compensation_;
    }
    std::span<const scalar> velocityDivergence;
    if (schemes_.divergenceSource) {
        velocityDivergence_.resize(particles_.size());
        divergence(list, kernel_, schemes_.gradientCorrection, particles_.position(), particles_.U(),
                   walls_->divergenceNeighbours(), walls_->solvers(), velocityDivergence_);
        velocityDivergence = velocityDivergence_;
    }
    // Against its moving mean the compressibility term needs one: the first step solves
    // without the term, and its pressure starts the mean (updateMeanPressure()). The term
    // then grows to full strength over three mean times: switched on at once, it held the
    // water to the first step's pressure while the lattice settled, and a 3D still tank's
    // bed swung by 8 % before it came to rest (docs/history.md).
    scalar compressibility = schemes_.compressibility;
    std::span<const scalar> compressibilityReference;
    if (schemes_.compressibilityAgainstMean()) {
        if (haveMeanPressure_) {
            compressibilityReference = particles_.get<scalar>(meanPressureField);
            const scalar age = runTime_.value() - meanPressureStart_;
            compressibility *= std::min(scalar(1), age / (3 * schemes_.compressibilityMeanTime));
        } else {
            compressibility = 0;
        }
    }
    const PressureEquationInput input{list,
                                      particles_.position(),
                                      particles_.type(),
                                      nStar_,
                                      freeSurface_,
                                      compensation,
                                      velocityDivergence,
                                      particles_.U(),
                                      rho_,
                                      dt,
                                      schemes_.sourceRelaxation,
                                      compressibility,
                                      bodyForce_,
                                      wallAccelerations_,
                                      compressibilityReference};
    assemblePressureSystem(kernel_, *walls_, input, system_);
}

void MpsSolver::solvePressure()
{
    {
        const auto scope = timers_.measure(TimedStage::solve);
        solution_ = system_.gather(particles_.p());
        if (parallel_) {
            lastSolve_ = pressureSolver_->solve(system_.matrix, system_.source, solution_,
                                                parallel_->partition(system_));
        } else {
            lastSolve_ = pressureSolver_->solve(system_.matrix, system_.source, solution_);
        }
        system_.scatter(solution_, particles_.p());
        if (parallel_) {
            parallel_->update(particles_.p());
            if (!walls_->symmetricMatrix()) {
                // A Neumann wall's partner may be a copy, whose pressure the solve did not
                // give here: the walls again from their partners' pressures as solved, then
                // the copies of the walls from their owners.
                solution_ = system_.gather(particles_.p());
                system_.scatter(solution_, particles_.p());
                parallel_->update(particles_.p());
            }
        }
        if (schemes_.clampNegativePressure) {
            for (scalar& p : particles_.p()) {
                p = std::max(p, scalar(0));
            }
        }
        if (schemes_.compressibilityAgainstMean()) {
            updateMeanPressure();
        }
    }
    if (lastSolve_.converged) {
        failuresInRow_ = 0;
        return;
    }
    ++failures_;
    ++failuresInRow_;
    std::ostringstream s;
    s << "time " << runTime_.value() << ", step " << runTime_.timeIndex() << ": pressure solve did not converge ("
      << lastSolve_.iterations << " iterations, residual " << lastSolve_.residual << ", " << failuresInRow_
      << " in a row of at most " << pressureSettings_.maxFailures << ")";
    if (failuresInRow_ >= pressureSettings_.maxFailures) {
        throw Error(s.str() + "; giving up (raise maxIter or maxFailures in system/mpsSolution, or lower maxCo)");
    }
    logWarning(s.str());
}

void MpsSolver::updateMeanPressure()
{
    auto& mean = particles_.get<scalar>(meanPressureField);
    const auto& p = particles_.p();
    if (!haveMeanPressure_) {
        std::copy(p.begin(), p.end(), mean.begin());
        haveMeanPressure_ = true;
        meanPressureStart_ = runTime_.value();
        return;
    }
    // An exponential moving average over compressibilityMeanTime, whatever the step.
    const scalar weight = std::min(scalar(1), runTime_.deltaT() / schemes_.compressibilityMeanTime);
    for (std::size_t i = 0; i < mean.size(); ++i) {
        mean[i] += weight * (p[i] - mean[i]);
    }
}

void MpsSolver::correct()
{
    const auto scope = timers_.measure(TimedStage::correction);
    const std::size_t count = particles_.size();
    const Mask interacting = walls_->interacting();
    const Mask fluidMask = walls_->fluid();
    minimumMask_.resize(count);
    gradientMask_.resize(count);
    // Walls whose pressure was not solved (dry, or with no fluid near) carry no pressure
    // information: p = 0 there is not the continuation of the fluid's field, and beside
    // the water line it would tilt the gradient towards the wall.
    for (std::size_t i = 0; i < count; ++i) {
        minimumMask_[i] = interacting[i] && system_.solved(i);
        gradientMask_[i] = fluidMask[i] || minimumMask_[i];
    }
    // At rest the pressure grows at rho f.
    const GradientForm form{schemes_.gradient, schemes_.gradientCorrection, rho_ * bodyForce_.norm()};
    StepContext context = stepContext(search_->neighbours());
    numerics::correct(context, form, {gradientMask_, minimumMask_, fluidMask}, startPositions_, pressureGradient_);
    for (Model* model : models_->at(Stage::motion)) {
        model->respond(context, bodyForce_, wallAccelerations_);
    }
}

void MpsSolver::shift()
{
    if (models_->at(Stage::shifting).empty()) {
        return;
    }
    const auto scope = timers_.measure(TimedStage::shifting);
    if (parallel_) {
        parallel_->update(particles_, {"position", "U"});
    }
    StepContext context = stepContext(search_->neighbours());
    for (Model* model : models_->at(Stage::shifting)) {
        model->shift(context);
    }
}

void MpsSolver::check()
{
    const auto scope = timers_.measure(TimedStage::checks);
    if (parallel_) {
        // From here on each process holds its own particles only.
        parallel_->dropHalo(particles_);
        const std::size_t own = particles_.size();
        nCurrent_.resize(own);
        nStar_.resize(own);
        freeSurface_.resize(own);
        checkHaloMargin();
    }
    checkFinite("the pressure correction");
    if (schemes_.densityErrorCompensation) {
        particles_.get<scalar>(previousDensityField) = nCurrent_;
    }
    auto& flags = particles_.get<label>(freeSurfaceField);
    std::copy(freeSurface_.begin(), freeSurface_.end(), flags.begin());
    removeEscapedParticles();
    checkRunaway();
}

void MpsSolver::checkFinite(const char* stage) const
{
    const auto& x = particles_.position();
    const auto& u = particles_.U();
    const auto& p = particles_.p();
    std::string failure;
    for (std::size_t i = 0; i < x.size() && failure.empty(); ++i) {
        if (!x[i].allFinite() || !u[i].allFinite() || !std::isfinite(p[i])) {
            std::ostringstream s;
            s << "non-finite value after " << stage << " at time " << runTime_.value() << ", step "
              << runTime_.timeIndex() << ": particle " << i << " (type " << particles_.type()[i]
              << ") position " << vectorText(x[i]) << " U " << vectorText(u[i]) << " p " << p[i]
              << "; the last state written is valid (try a smaller maxCo or maxDeltaT)";
            failure = s.str();
        }
    }
    failTogether(failure);
}

void MpsSolver::failTogether(const std::string& failure) const
{
    const bool failed = parallel_ ? parallel_->comm().any(!failure.empty()) : !failure.empty();
    if (!failed) {
        return;
    }
    throw Error(failure.empty() ? "stopped at time " + std::to_string(runTime_.value()) + ", step " +
                                      std::to_string(runTime_.timeIndex()) + ": another process failed"
                                : failure);
}

void MpsSolver::checkHaloMargin() const
{
    const auto& x = particles_.position();
    scalar moved = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        moved = std::max(moved, (x[i] - startPositions_[i]).norm());
    }
    moved = parallel_->comm().max(moved);
    const scalar margin = parallel_->margin();
    if (moved > 0.5 * margin) {
        std::ostringstream s;
        s << "time " << runTime_.value() << ", step " << runTime_.timeIndex() << ": a particle moved "
          << moved / kernel_.l0 << " l0 in one step, more than half the halo's margin of " << margin / kernel_.l0
          << " l0 beyond the support radius, so neighbours on other processes may have been missed; lower "
          << "maxCo or maxDeltaT, or raise the neighbour search's skin";
        throw Error(s.str());
    }
}

void MpsSolver::removeEscapedParticles()
{
    const auto& x = particles_.position();
    const auto& u = particles_.U();
    const auto& types = particles_.type();
    std::vector<bool> remove(x.size(), false);
    std::size_t lost = 0;
    std::size_t outflow = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (types[i] != fluid) {
            continue;
        }
        // A particle shot out faster than the flow can move is as lost as one outside the box.
        const bool outside = !domain_.contains(x[i], kernel_.dimension);
        if (!outside && !(u[i].norm() > runaway_.maxSpeed)) {
            continue;
        }
        remove[i] = true;
        if (outside && domain_.beyondOpenFacesOnly(x[i], kernel_.dimension)) {
            ++outflow;  // left by design, through an open face of the domain
            continue;
        }
        if (lost++ == 0 && !parallel_) {
            std::ostringstream s;
            s << "time " << runTime_.value() << ", step " << runTime_.timeIndex() << ": particle " << i << " at " << vectorText(x[i]);
            if (outside) {
                s << " left the domain";
            } else {
                s << " moves at " << u[i].norm() << " m/s, above runaway { maxSpeed " << runaway_.maxSpeed << "; }";
            }
            logWarning(s.str() + " and is removed");
        }
    }
    if (parallel_) {
        // The counts of all processes, logged by the master; the list is rebuilt next step.
        lost = static_cast<std::size_t>(parallel_->comm().sum(static_cast<std::int64_t>(lost)));
        outflow = static_cast<std::size_t>(parallel_->comm().sum(static_cast<std::int64_t>(outflow)));
    }
    if (lost + outflow == 0) {
        return;
    }
    if (lost > 1 || (parallel_ && lost > 0)) {
        logWarning(std::to_string(lost) + " particles left the domain or ran away in this step");
    }
    if (outflow > 0) {
        log_ << "time " << runTime_.value() << ", step " << runTime_.timeIndex() << ": " << outflow
             << " particle(s) left through the open faces of the domain\n";
    }
    removed_ += static_cast<label>(lost + outflow);
    outflow_ += static_cast<label>(outflow);
    if (!parallel_) {
        compactedList_ = compacted(currentNeighbours(), remove);
    }
    particles_.removeIf(remove);
    eraseRemoved(freeSurface_, remove);
    eraseRemoved(nStar_, remove);
    walls_->updateMasks(particles_.type());
}

void MpsSolver::checkRunaway() const
{
    std::size_t fluidCount = 0;
    for (const label t : particles_.type()) {
        fluidCount += t == fluid;
    }
    if (parallel_) {
        fluidCount = static_cast<std::size_t>(parallel_->comm().sum(static_cast<std::int64_t>(fluidCount)));
    }
    // Outflow through open faces is by design: only the others tell of a blow-up.
    const label lostCount = removed_ - outflow_;
    const scalar lost = static_cast<scalar>(lostCount) / static_cast<scalar>(fluidCount + removed_);
    if (lost > runaway_.maxLostFraction) {
        std::ostringstream s;
        s << lostCount << " of " << fluidCount + removed_ << " fluid particles have left the domain or run "
          << "away by time " << runTime_.value() << ", step " << runTime_.timeIndex() << ", more than runaway { maxLostFraction "
          << runaway_.maxLostFraction << "; } (system/mpsSolution): the flow has blown up; the last "
          << "state written is valid (try a smaller maxCo or maxDeltaT)";
        throw Error(s.str());
    }
}

void MpsSolver::callFunctionObjects(void (FunctionObject::*call)(const ParticleState&))
{
    if (parallel_) {
        callFunctionObjectsOnMaster(call);
        return;
    }
    const SolverStep step{kernel_, currentNeighbours(), nStar_, freeSurface_, lastSolve_.iterations,
                          lastSolve_.converged, removed_, outflow_, models_.get()};
    const ParticleState state{runTime_.value(), runTime_.timeIndex(), runTime_.deltaT(), particles_, &step};
    for (const auto& object : functionObjects_) {
        (object.get()->*call)(state);
    }
}

// The master decides whether an object samples now; only then are the particles gathered,
// with the step's number density and, on the master, their neighbours.
void MpsSolver::callFunctionObjectsOnMaster(void (FunctionObject::*call)(const ParticleState&))
{
    const parallel::Communicator& comm = parallel_->comm();
    parallel::Buffer due(1, 0);
    bool neighbours = false;
    for (const auto& object : functionObjects_) {
        if (call != &FunctionObject::execute ||
            object->dueAfterStep(runTime_.value(), runTime_.timeIndex(), runTime_.deltaT())) {
            due[0] = 1;
            neighbours = neighbours || object->needsNeighbours();
        }
    }
    comm.broadcast(due);
    if (!due[0]) {
        return;
    }
    const std::string densityField = "numberDensity";
    gathered_ = parallel_->gathered(particles_, {{densityField, &nStar_}});
    if (!comm.master()) {
        return;
    }
    const std::vector<scalar> density = gathered_.get<scalar>(densityField);
    gathered_.erase(densityField);
    const auto& flags = gathered_.get<label>(freeSurfaceField);
    const std::vector<std::uint8_t> surface(flags.begin(), flags.end());
    gatheredList_ = neighbours ? neighboursOnce(gathered_.position(), kernel_.dimension, kernel_.l0, kernel_.maxRadius())
                               : NeighbourList{};
    const SolverStep step{kernel_, *gatheredList_, density, surface, lastSolve_.iterations,
                          lastSolve_.converged, removed_, outflow_, models_.get()};
    const ParticleState state{runTime_.value(), runTime_.timeIndex(), runTime_.deltaT(), gathered_, &step};
    for (const auto& object : functionObjects_) {
        (object.get()->*call)(state);
    }
}

void MpsSolver::write()
{
    const auto scope = timers_.measure(TimedStage::output);
    const bool writes = !parallel_ || parallel_->comm().master();
    runTime_.write([&](const std::string& name) {
        Dictionary uniform("uniform/time");
        uniform.set<scalar>("value", runTime_.value());
        uniform.set<std::string>("name", name);
        uniform.set<label>("index", runTime_.timeIndex());
        uniform.set<scalar>("deltaT", runTime_.deltaT());
        uniform.set<label>("removedParticles", removed_);
        uniform.set<label>("outflowParticles", outflow_);
        uniform.set<scalar>("defaultMaxSpeed", std::isfinite(defaultMaxSpeed_) ? defaultMaxSpeed_ : 0);
        if (schemes_.compressibilityAgainstMean() && haveMeanPressure_) {
            uniform.set<scalar>("meanPressureStart", meanPressureStart_);
        }
        for (const auto& model : models_->models()) {
            model->writeState(uniform.setDict(model->name()));
            if (uniform.subDict(model->name()).empty()) {
                uniform.remove(model->name());
            }
        }
        const ControlDict& control = runTime_.control();
        if (parallel_) {
            gathered_ = parallel_->gathered(particles_);
        }
        if (writes) {
            writeTimeFolder(case_, name, parallel_ ? gathered_ : particles_, uniform,
                            TimeFolderWriteOptions{control.writeFormat, control.writePrecision});
        }
        callFunctionObjects(&FunctionObject::write);
        log_ << "Writing time " << name << "\n";
    }, writes);
}

void MpsSolver::logStep(scalar speed) const
{
    char line[200];
    std::snprintf(line, sizeof line,
                  "Time = %-12.6g deltaT = %-10.4g Co = %-8.3g p: %d iterations, residual "
                  "%.3g  freeSurface = %zu\n",
                  runTime_.value(), runTime_.deltaT(), speed * runTime_.deltaT() / kernel_.l0,
                  lastSolve_.iterations, lastSolve_.residual, freeSurfaceCount_);
    log_ << line;
    if (parallel_) {
        std::snprintf(line, sizeof line, "    processes: imbalance %.3g, halo and communication %.3g ms\n",
                      parallel_->imbalance(), 1e3 * parallel_->comm().max(parallel_->lastStepCommunication()));
        log_ << line;
    }
}

RunSummary MpsSolver::run()
{
    RunSummary summary;
    if (!runTime_.run()) {
        log_ << "Nothing to do: start time " << runTime_.startTimeName() << " is not before endTime "
             << runTime_.control().endTime << std::endl;
        return summary;
    }
    startFromCurrentState();
    ProgressLog progress;
    while (runTime_.run()) {
        prepareStep();
        const scalar speed = courantSpeed();
        runTime_.adjustDeltaT(speed, kernel_.l0);
        ++runTime_;
        advance();
        ++summary.steps;
        std::int64_t fluidCount = std::count(particles_.type().begin(), particles_.type().end(), fluid);
        if (parallel_) {
            fluidCount = parallel_->comm().sum(fluidCount);
        }
        summary.fluidParticleSteps += static_cast<scalar>(fluidCount);
        {
            const auto scope = timers_.measure(TimedStage::functionObjects);
            callFunctionObjects(&FunctionObject::execute);
        }
        logStep(speed);
        if (runTime_.writeTime()) {
            write();
            startFromCurrentState();
        }
        progress.report(log_, runTime_);
    }
    for (const auto& object : functionObjects_) {
        object->end();
    }
    summary.wallTime = progress.elapsed();
    summary.removedParticles = removed_;
    summary.outflowParticles = outflow_;
    summary.pressureFailures = failures_;
    logSummary(summary);
    return summary;
}

void MpsSolver::logSummary(const RunSummary& summary)
{
    log_ << "\nExecutionTime = " << summary.wallTime << " s  (" << summary.steps << " steps)\n";
    log_ << "Stage times:\n";
    timers_.print(log_, summary.fluidParticleSteps);
    const scalar perParticleStep =
        summary.fluidParticleSteps > 0 ? 1e6 * summary.wallTime / summary.fluidParticleSteps : 0;
    log_ << "Fluid particle-steps: " << summary.fluidParticleSteps << ", "
         << (summary.wallTime > 0 ? summary.fluidParticleSteps / summary.wallTime : 0) << " per second, "
         << perParticleStep << " us per particle-step\n";
    if (parallel_) {
        // Each process's share: its particles now, its wall time and its communication.
        const parallel::Communicator& comm = parallel_->comm();
        const std::vector<int> one(static_cast<std::size_t>(comm.size()), 1);
        std::vector<scalar> walls(one.size());
        std::vector<scalar> communication(one.size());
        const scalar mine[2] = {summary.wallTime, parallel_->communicationTime()};
        comm.allGather(std::span<const scalar>(mine, 1), one, walls);
        comm.allGather(std::span<const scalar>(mine + 1, 1), one, communication);
        for (std::size_t r = 0; r < one.size(); ++r) {
            log_ << "Process " << r << ": " << parallel_->counts()[r] << " particles, wall time " << walls[r]
                 << " s, halo and communication " << communication[r] << " s\n";
        }
        log_ << "Processes: " << comm.size() << ", halo and communication "
             << *std::max_element(communication.begin(), communication.end()) << " s at most (mean "
             << std::accumulate(communication.begin(), communication.end(), 0.0) / comm.size() << " s), wall time "
             << *std::max_element(walls.begin(), walls.end()) << " s at most\n";
    }
    log_ << "Particles removed (left the domain): " << removed_ << ", of which " << outflow_
         << " through its open faces; pressure solves not converged: " << failures_ << std::endl;
}

} // namespace mps::numerics
