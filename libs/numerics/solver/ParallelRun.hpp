#pragma once
// Description
//     What `mpsSolve -parallel` adds to the time loop (mpirun -np N mpsSolve -parallel):
//     each process owns the particles in its subdomain (system/decomposeParDict) and keeps
//     halo copies of the others' within the largest support radius and a margin (the
//     neighbour search's skin, at least l0) around it. Before every step the particles
//     that crossed into another subdomain migrate to it and the halo is built anew, so the
//     stages run on each process as on one, on its own particles and their copies; after
//     each stage that changes what a neighbour reads (velocities, positions, free-surface
//     flags, pressures) the copies are updated from their owners. The pressure equation is
//     one system over all processes (partition()), solved by a distributed solver.
//     Particles keep the index they had in the start state (field `particleId`), so the
//     time folders written by the master (gathered()) list them in the order one process
//     writes, and a run restarts on any number of processes.
//     Every process reads the start state; all cut it the same way.
//
//     The time spent communicating (migration, halo builds and updates, gathers) and the
//     load imbalance (the largest particle count over the mean) are reported per step.

#include "core/Case.hpp"
#include "core/ParticleFields.hpp"
#include "numerics/neighbours/NeighbourList.hpp"
#include "numerics/pressure/PressurePoisson.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/Halo.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace mps::numerics {

class ParallelRun {
public:
    static inline const std::string idField = "particleId";

    // The halo reaches `reach` (what the own rows read) and `margin` (what the particles
    // may move until it is built again) beyond the subdomain.
    ParallelRun(const Case& simulationCase, const parallel::Communicator& comm, int dimension, scalar reach,
                scalar margin);

    const parallel::Communicator& comm() const { return comm_; }
    const parallel::DecomposeSettings& settings() const { return settings_; }
    scalar haloWidth() const { return reach_ + margin_; }
    scalar margin() const { return margin_; }

    // Keeps this process's share of the whole start state, which every process read;
    // numbers the particles in their order. `domain`: the solver's, for method simple.
    void distribute(ParticleFields& particles, const Bounds& domain);
    // Before a step: the halo dropped, the subdomains cut anew when rebalancing is due,
    // particles migrated to their subdomains, the halo built. Returns the imbalance before
    // a rebalancing, or a negative number when there was none.
    scalar redistribute(ParticleFields& particles, label step);
    // Removes the halo copies; the particles are this process's own again.
    void dropHalo(ParticleFields& particles) const { halo_.drop(particles); }
    bool hasHalo(const ParticleFields& particles) const { return particles.size() > halo_.owned(); }

    std::size_t owned() const { return halo_.owned(); }
    void update(ParticleFields& particles, const std::vector<std::string>& fields);
    template <class T> void update(std::vector<T>& values)
    {
        const Clock clock(*this);
        halo_.update(values);
    }

    // The share of the pressure system this process holds: its own unknowns (the first
    // rows: the system numbers unknowns in particle order, own particles first), and the
    // global rows of the halo's from their owners.
    UnknownPartition partition(const PressureSystem& system);

    // On the master, every process's own particles in start-state order, without the
    // particleId field; empty elsewhere. `extra` (per particle) is gathered alongside
    // into the fields of those names.
    ParticleFields gathered(const ParticleFields& particles,
                            const std::vector<std::pair<std::string, const std::vector<scalar>*>>& extra = {});

    // The particle counts of the processes, by rank, and their imbalance.
    const std::vector<std::int64_t>& counts() const { return counts_; }
    scalar imbalance() const { return parallel::imbalance(counts_); }
    // Seconds spent communicating, over the run and in the last step.
    scalar communicationTime() const { return total_; }
    scalar lastStepCommunication() const { return lastStep_; }

private:
    class Clock {
    public:
        explicit Clock(ParallelRun& run) : run_(run), start_(std::chrono::steady_clock::now()) {}
        ~Clock()
        {
            const scalar s = std::chrono::duration<scalar>(std::chrono::steady_clock::now() - start_).count();
            run_.total_ += s;
            run_.lastStep_ += s;
        }
        Clock(const Clock&) = delete;
        Clock& operator=(const Clock&) = delete;

    private:
        ParallelRun& run_;
        std::chrono::steady_clock::time_point start_;
    };

    void rebalance(const ParticleFields& particles);

    const parallel::Communicator& comm_;
    parallel::DecomposeSettings settings_;
    int dimension_ = 2;
    scalar reach_ = 0;
    scalar margin_ = 0;
    parallel::Decomposition decomposition_;
    parallel::Halo halo_;
    std::vector<std::int64_t> counts_;
    std::vector<std::int64_t> globalUnknown_;
    scalar total_ = 0;
    scalar lastStep_ = 0;
};

} // namespace mps::numerics
