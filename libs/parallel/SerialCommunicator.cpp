// The communicator of a build without MPI (-DMPS_MPI=OFF): this process alone.
#include "parallel/Communicator.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cstdlib>

namespace mps::parallel {

namespace {

const char* noMpi = "this build has no MPI (configured with -DMPS_MPI=OFF); build with -DMPS_MPI=ON to run "
                    "in parallel";

} // namespace

void ensureMpi()
{
    throw Error(noMpi);
}

bool Communicator::available()
{
    return false;
}

const Communicator& Communicator::world()
{
    throw Error(noMpi);
}

const Communicator& Communicator::self()
{
    static const Communicator instance(0, 1, nullptr);
    return instance;
}

const void* Communicator::mpiHandle() const
{
    throw Error(noMpi);
}

double Communicator::sum(double value) const { return value; }
void Communicator::sum(std::span<double>) const {}
std::vector<Buffer> Communicator::allGather(const Buffer& buffer) const { return {buffer}; }

void Communicator::allGather(std::span<const double> mine, std::span<const int>, std::span<double> all) const
{
    std::copy(mine.begin(), mine.end(), all.begin());
}
std::int64_t Communicator::sum(std::int64_t value) const { return value; }
double Communicator::max(double value) const { return value; }
bool Communicator::any(bool value) const { return value; }
std::vector<std::int64_t> Communicator::allGather(std::int64_t value) const { return {value}; }

std::vector<Buffer> Communicator::exchange(std::vector<Buffer> buffers) const
{
    return buffers;
}

std::vector<Buffer> Communicator::gatherToMaster(Buffer buffer) const
{
    std::vector<Buffer> all(1);
    all[0] = std::move(buffer);
    return all;
}

void Communicator::broadcast(Buffer&) const {}
void Communicator::barrier() const {}
int Communicator::localSize() const { return 1; }

void Communicator::abort(int code) const
{
    std::exit(code);
}

} // namespace mps::parallel
