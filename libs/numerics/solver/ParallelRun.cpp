#include "numerics/solver/ParallelRun.hpp"

#include "parallel/ParticleRows.hpp"

#include <algorithm>
#include <numeric>

namespace mps::numerics {

ParallelRun::ParallelRun(const Case& simulationCase, const parallel::Communicator& comm, int dimension,
                         scalar reach, scalar margin)
    : comm_(comm), dimension_(dimension), reach_(reach), margin_(margin)
{
    const Dictionary dict = simulationCase.readSystem("decomposeParDict");
    settings_ = parallel::DecomposeSettings::read(dict, dimension);
    if (settings_.subdomains != comm.size()) {
        throw dict.error("numberOfSubdomains", "numberOfSubdomains is " + std::to_string(settings_.subdomains) +
                                                   ", but the run has " + std::to_string(comm.size()) +
                                                   " processes (mpirun -np " + std::to_string(settings_.subdomains) +
                                                   " mpsSolve -parallel)");
    }
}

void ParallelRun::distribute(ParticleFields& particles, const Bounds& domain)
{
    const Clock clock(*this);
    auto& id = particles.add<label>(idField);
    std::iota(id.begin(), id.end(), label{0});
    decomposition_ = parallel::Decomposition::make(settings_, domain, particles.position(), dimension_);
    std::vector<bool> other(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
        other[i] = decomposition_.owner(particles.position()[i]) != comm_.rank();
    }
    particles.removeIf(other);
    halo_ = parallel::Halo();
    halo_.build(particles, decomposition_, haloWidth(), comm_);
    counts_ = comm_.allGather(static_cast<std::int64_t>(halo_.owned()));
}

scalar ParallelRun::redistribute(ParticleFields& particles, label step)
{
    lastStep_ = 0;
    const Clock clock(*this);
    halo_.drop(particles);
    scalar before = -1;
    if (settings_.rebalanceInterval > 0 && step % settings_.rebalanceInterval == 0 &&
        imbalance() > settings_.maxImbalance) {
        before = imbalance();
        rebalance(particles);
    }
    parallel::migrate(particles, decomposition_, comm_);
    halo_.build(particles, decomposition_, haloWidth(), comm_);
    counts_ = comm_.allGather(static_cast<std::int64_t>(halo_.owned()));
    return before;
}

// The master cuts all positions anew and sends the boxes to every process.
void ParallelRun::rebalance(const ParticleFields& particles)
{
    const std::vector<Vector> positions =
        parallel::joined<Vector>(comm_.gatherToMaster(parallel::bytesOf(std::span<const Vector>(particles.position()))));
    parallel::Buffer boxes;
    if (comm_.master()) {
        const auto cut = parallel::Decomposition::recursiveBisection(positions, comm_.size(), dimension_);
        std::vector<Vector> corners;
        for (const Bounds& box : cut.boxes()) {
            corners.push_back(box.min);
            corners.push_back(box.max);
        }
        boxes = parallel::bytesOf(std::span<const Vector>(corners));
    }
    comm_.broadcast(boxes);
    const std::vector<Vector> corners = parallel::joined<Vector>({boxes});
    std::vector<Bounds> cut;
    for (std::size_t r = 0; r < corners.size(); r += 2) {
        cut.push_back(Bounds{corners[r], corners[r + 1]});
    }
    decomposition_ = parallel::Decomposition(std::move(cut));
}

void ParallelRun::update(ParticleFields& particles, const std::vector<std::string>& fields)
{
    const Clock clock(*this);
    halo_.update(particles, fields);
}

UnknownPartition ParallelRun::partition(const PressureSystem& system)
{
    const Clock clock(*this);
    const std::size_t own = halo_.owned();
    std::size_t ownedRows = 0;
    while (ownedRows < system.size() && system.particleOf[ownedRows] < own) {
        ++ownedRows;
    }
    const std::vector<std::int64_t> rows = comm_.allGather(static_cast<std::int64_t>(ownedRows));
    const std::int64_t first =
        std::accumulate(rows.begin(), rows.begin() + comm_.rank(), std::int64_t{0});
    globalUnknown_.assign(system.unknownOf.size(), -1);
    for (std::size_t i = 0; i < own; ++i) {
        if (system.unknownOf[i] >= 0) {
            globalUnknown_[i] = first + system.unknownOf[i];
        }
    }
    halo_.update(globalUnknown_);
    UnknownPartition partition;
    partition.communicator = &comm_;
    partition.ownedRows = ownedRows;
    partition.globalRows = std::accumulate(rows.begin(), rows.end(), std::int64_t{0});
    partition.globalIndex.resize(system.size());
    for (std::size_t row = 0; row < system.size(); ++row) {
        partition.globalIndex[row] = globalUnknown_[system.particleOf[row]];
    }
    return partition;
}

ParticleFields ParallelRun::gathered(const ParticleFields& particles,
                                     const std::vector<std::pair<std::string, const std::vector<scalar>*>>& extra)
{
    const Clock clock(*this);
    const std::size_t own = halo_.owned();
    ParticleFields mine = particles;
    mine.resize(own);
    for (const auto& [name, values] : extra) {
        mine.insert(name, ScalarField(values->begin(), values->begin() + static_cast<std::ptrdiff_t>(own)));
    }
    parallel::Buffer buffer;
    if (!comm_.master()) {
        std::vector<std::size_t> rows(own);
        std::iota(rows.begin(), rows.end(), std::size_t{0});
        parallel::appendParticles(buffer, mine, rows);
    }
    const std::vector<parallel::Buffer> all = comm_.gatherToMaster(std::move(buffer));
    if (!comm_.master()) {
        return ParticleFields();
    }
    for (std::size_t r = 1; r < all.size(); ++r) {
        parallel::BufferReader reader(all[r]);
        parallel::readParticles(reader, mine);
    }
    const auto& id = mine.get<label>(idField);
    std::vector<std::size_t> order(mine.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return id[a] < id[b]; });
    mine.permute(order);
    mine.erase(idField);
    return mine;
}

} // namespace mps::numerics
