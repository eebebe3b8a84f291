#include "parallel/Communicator.hpp"

#include "core/Error.hpp"

#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace mps::parallel {

namespace {

// MPI for this process: initialised by the first ensureMpi(), finalised at exit unless
// someone else initialised it. A function-local static, so that it is destroyed after the
// sessions of the libraries that start after it (PETSc, hypre).
class MpiSession {
public:
    MpiSession()
    {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised) {
            int provided = 0;
            // Only the main thread calls MPI (the OpenMP threads compute between calls).
            MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
            owns_ = true;
        }
    }
    ~MpiSession()
    {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (owns_ && !finalised) {
            MPI_Finalize();
        }
    }
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

private:
    bool owns_ = false;
};

const MPI_Comm worldComm = MPI_COMM_WORLD;
const MPI_Comm selfComm = MPI_COMM_SELF;

MPI_Comm comm(const void* handle)
{
    return *static_cast<const MPI_Comm*>(handle);
}

// One value reduced over the processes (the value itself on one).
template <class T> T allReduce(T value, MPI_Datatype type, MPI_Op operation, int size, const void* handle)
{
    if (size == 1) {
        return value;
    }
    T result{};
    MPI_Allreduce(&value, &result, 1, type, operation, comm(handle));
    return result;
}

// Where each rank's part starts in an all-gather of these counts.
std::vector<int> offsetsOf(std::span<const int> counts)
{
    std::vector<int> offsets(counts.size(), 0);
    std::partial_sum(counts.begin(), counts.end() - 1, offsets.begin() + 1);
    return offsets;
}

} // namespace

void ensureMpi()
{
    static const MpiSession session;
}

bool Communicator::available()
{
    return true;
}

const Communicator& Communicator::world()
{
    static const Communicator instance = [] {
        ensureMpi();
        int rank = 0;
        int size = 1;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank);
        MPI_Comm_size(MPI_COMM_WORLD, &size);
        return Communicator(rank, size, &worldComm);
    }();
    return instance;
}

const Communicator& Communicator::self()
{
    static const Communicator instance(0, 1, &selfComm);
    return instance;
}

const void* Communicator::mpiHandle() const
{
    ensureMpi();
    return handle_;
}

double Communicator::sum(double value) const
{
    return allReduce(value, MPI_DOUBLE, MPI_SUM, size_, handle_);
}

void Communicator::sum(std::span<double> values) const
{
    if (size_ > 1 && !values.empty()) {
        MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM,
                      comm(handle_));
    }
}

std::vector<Buffer> Communicator::allGather(const Buffer& buffer) const
{
    std::vector<Buffer> all(static_cast<std::size_t>(size_));
    if (size_ == 1) {
        all[0] = buffer;
        return all;
    }
    const std::vector<std::int64_t> sizes = allGather(static_cast<std::int64_t>(buffer.size()));
    const std::vector<int> counts(sizes.begin(), sizes.end());
    const std::vector<int> offsets = offsetsOf(counts);
    Buffer joined(static_cast<std::size_t>(offsets.back() + counts.back()));
    MPI_Allgatherv(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, joined.data(), counts.data(),
                   offsets.data(), MPI_BYTE, comm(handle_));
    for (std::size_t r = 0; r < all.size(); ++r) {
        all[r].assign(joined.begin() + offsets[r], joined.begin() + offsets[r] + counts[r]);
    }
    return all;
}

void Communicator::allGather(std::span<const double> mine, std::span<const int> counts, std::span<double> all) const
{
    if (size_ == 1) {
        std::copy(mine.begin(), mine.end(), all.begin());
        return;
    }
    const std::vector<int> offsets = offsetsOf(counts);
    MPI_Allgatherv(mine.data(), static_cast<int>(mine.size()), MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                   MPI_DOUBLE, comm(handle_));
}

std::int64_t Communicator::sum(std::int64_t value) const
{
    return allReduce(value, MPI_INT64_T, MPI_SUM, size_, handle_);
}

double Communicator::max(double value) const
{
    return allReduce(value, MPI_DOUBLE, MPI_MAX, size_, handle_);
}

bool Communicator::any(bool value) const
{
    return sum(std::int64_t{value ? 1 : 0}) > 0;
}

std::vector<std::int64_t> Communicator::allGather(std::int64_t value) const
{
    std::vector<std::int64_t> values(static_cast<std::size_t>(size_), value);
    if (size_ > 1) {
        MPI_Allgather(&value, 1, MPI_INT64_T, values.data(), 1, MPI_INT64_T, comm(handle_));
    }
    return values;
}

std::vector<Buffer> Communicator::exchange(std::vector<Buffer> buffers) const
{
    if (buffers.size() != static_cast<std::size_t>(size_)) {
        throw Error("Communicator::exchange: " + std::to_string(buffers.size()) + " buffers for " +
                    std::to_string(size_) + " processes");
    }
    std::vector<Buffer> received(buffers.size());
    if (size_ == 1) {
        received[0] = std::move(buffers[0]);
        return received;
    }
    // The sizes first, then the bytes, all pairs at once.
    std::vector<long long> sendCounts(buffers.size());
    std::vector<long long> receiveCounts(buffers.size());
    for (std::size_t r = 0; r < buffers.size(); ++r) {
        sendCounts[r] = static_cast<long long>(buffers[r].size());
    }
    MPI_Alltoall(sendCounts.data(), 1, MPI_LONG_LONG, receiveCounts.data(), 1, MPI_LONG_LONG, comm(handle_));
    std::vector<MPI_Request> requests;
    requests.reserve(2 * buffers.size());
    for (std::size_t r = 0; r < buffers.size(); ++r) {
        received[r].resize(static_cast<std::size_t>(receiveCounts[r]));
        if (receiveCounts[r] > 0) {
            requests.emplace_back();
            MPI_Irecv(received[r].data(), static_cast<int>(receiveCounts[r]), MPI_BYTE, static_cast<int>(r), 0,
                      comm(handle_), &requests.back());
        }
    }
    for (std::size_t r = 0; r < buffers.size(); ++r) {
        if (sendCounts[r] > 0) {
            requests.emplace_back();
            MPI_Isend(buffers[r].data(), static_cast<int>(sendCounts[r]), MPI_BYTE, static_cast<int>(r), 0,
                      comm(handle_), &requests.back());
        }
    }
    MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
    return received;
}

std::vector<Buffer> Communicator::gatherToMaster(Buffer buffer) const
{
    if (size_ == 1) {
        std::vector<Buffer> all(1);
        all[0] = std::move(buffer);
        return all;
    }
    const std::vector<std::int64_t> sizes = allGather(static_cast<std::int64_t>(buffer.size()));
    std::vector<Buffer> all;
    if (!master()) {
        MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, 0, 1, comm(handle_));
        return all;
    }
    all.resize(static_cast<std::size_t>(size_));
    all[0] = std::move(buffer);
    for (int r = 1; r < size_; ++r) {
        all[static_cast<std::size_t>(r)].resize(static_cast<std::size_t>(sizes[static_cast<std::size_t>(r)]));
        MPI_Recv(all[static_cast<std::size_t>(r)].data(), static_cast<int>(sizes[static_cast<std::size_t>(r)]), MPI_BYTE,
                 r, 1, comm(handle_), MPI_STATUS_IGNORE);
    }
    return all;
}

void Communicator::broadcast(Buffer& buffer) const
{
    if (size_ == 1) {
        return;
    }
    std::int64_t size = static_cast<std::int64_t>(buffer.size());
    MPI_Bcast(&size, 1, MPI_INT64_T, 0, comm(handle_));
    buffer.resize(static_cast<std::size_t>(size));
    MPI_Bcast(buffer.data(), static_cast<int>(size), MPI_BYTE, 0, comm(handle_));
}

void Communicator::abort(int code) const
{
    MPI_Abort(comm(handle_), code);
    std::exit(code);  // not reached: MPI_Abort does not return
}

int Communicator::localSize() const
{
    if (size_ == 1) {
        return 1;
    }
    MPI_Comm local;
    MPI_Comm_split_type(comm(handle_), MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
    int size = 1;
    MPI_Comm_size(local, &size);
    MPI_Comm_free(&local);
    return size;
}

void Communicator::barrier() const
{
    if (size_ > 1) {
        MPI_Barrier(comm(handle_));
    }
}

} // namespace mps::parallel
