#pragma once
// Description
//     The processes of one run and what they tell each other: sums and maxima over all,
//     byte buffers to each other process, a gather to the master (rank 0). A run started
//     with -parallel uses MPI's world (mpirun -np N); otherwise, and in a build without MPI
//     (-DMPS_MPI=OFF), the communicator is this process alone and every call is local.
//     MPI is initialised at the first use of world() and finalised when the process exits,
//     after the libraries that use it (PETSc, hypre) have finished.
//
// Usage
//     const auto& comm = mps::parallel::Communicator::world();
//     const double total = comm.sum(local);
//     auto received = comm.exchange(buffers);   // buffers[r]: the bytes for rank r

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mps::parallel {

using Buffer = std::vector<char>;

class Communicator {
public:
    // All processes of the run (MPI_COMM_WORLD); initialises MPI on first use. In a build
    // without MPI it is an Error to call this (the caller asked for -parallel).
    static const Communicator& world();
    // This process alone: every call is local.
    static const Communicator& self();
    // Whether this build has MPI (configured with -DMPS_MPI=ON).
    static bool available();

    int rank() const { return rank_; }
    int size() const { return size_; }
    bool master() const { return rank_ == 0; }

    double sum(double value) const;
    // Each value summed over the processes, in place.
    void sum(std::span<double> values) const;
    std::int64_t sum(std::int64_t value) const;
    double max(double value) const;
    bool any(bool value) const;
    // Every process's value, by rank.
    std::vector<std::int64_t> allGather(std::int64_t value) const;
    // Sends buffers[r] to rank r (buffers has size() entries; the own one is moved across
    // without MPI) and returns what each rank sent to this one, by rank.
    std::vector<Buffer> exchange(std::vector<Buffer> buffers) const;
    // Every rank's buffer on every rank, by rank.
    std::vector<Buffer> allGather(const Buffer& buffer) const;
    // Every rank's `mine` on every rank, one after another in `all`: rank r's are counts[r]
    // values (the counts known beforehand, one call).
    void allGather(std::span<const double> mine, std::span<const int> counts, std::span<double> all) const;
    // The master gets every rank's buffer, by rank; the others get an empty list.
    std::vector<Buffer> gatherToMaster(Buffer buffer) const;
    // The master's buffer on every rank.
    void broadcast(Buffer& buffer) const;
    void barrier() const;
    // Stops every process of the run with this exit code.
    [[noreturn]] void abort(int code) const;
    // How many of the processes run on this machine (this one included).
    int localSize() const;

    // Points to the MPI_Comm, for libraries that take one (PETSc); an Error for this
    // process alone in a build without MPI.
    const void* mpiHandle() const;

private:
    Communicator(int rank, int size, const void* handle) : rank_(rank), size_(size), handle_(handle) {}
    int rank_ = 0;
    int size_ = 1;
    const void* handle_ = nullptr;  // to an MPI_Comm; null in a build without MPI
};

// Initialises MPI if nothing has (hypre and PETSc call this before their own start-up), and
// finalises it at exit. An error in a build without MPI.
void ensureMpi();

} // namespace mps::parallel
