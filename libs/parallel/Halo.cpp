#include "parallel/Halo.hpp"

#include <numeric>

namespace mps::parallel {

void Halo::build(ParticleFields& particles, const Decomposition& decomposition, scalar width,
                 const Communicator& comm)
{
    comm_ = &comm;
    owned_ = particles.size();
    const auto ranks = static_cast<std::size_t>(comm.size());
    const auto& x = particles.position();
    sendRows_.assign(ranks, {});
    for (std::size_t r = 0; r < ranks; ++r) {
        if (static_cast<int>(r) == comm.rank()) {
            continue;
        }
        for (std::size_t i = 0; i < owned_; ++i) {
            if (decomposition.near(static_cast<int>(r), x[i], width)) {
                sendRows_[r].push_back(i);
            }
        }
    }
    std::vector<Buffer> buffers(ranks);
    for (std::size_t r = 0; r < ranks; ++r) {
        if (static_cast<int>(r) != comm.rank()) {
            appendParticles(buffers[r], particles, sendRows_[r]);
        }
    }
    const std::vector<Buffer> received = comm.exchange(std::move(buffers));
    receiveStart_.assign(ranks + 1, owned_);
    for (std::size_t r = 0; r < ranks; ++r) {
        receiveStart_[r] = particles.size();
        if (static_cast<int>(r) != comm.rank()) {
            BufferReader reader(received[r]);
            readParticles(reader, particles);
        }
    }
    receiveStart_[ranks] = particles.size();
    copies_ = particles.size() - owned_;
}

void Halo::update(ParticleFields& particles, const std::vector<std::string>& fields) const
{
    exchange([&](Buffer& buffer, const std::vector<std::size_t>& rows) { appendFieldRows(buffer, particles, fields, rows); },
             [&](BufferReader& reader, std::size_t first, std::size_t count) {
                 readFieldRows(reader, particles, fields, first, count);
             });
}

void Halo::drop(ParticleFields& particles) const
{
    particles.resize(owned_);
}

std::size_t Halo::sent() const
{
    return std::accumulate(sendRows_.begin(), sendRows_.end(), std::size_t{0},
                           [](std::size_t sum, const auto& rows) { return sum + rows.size(); });
}

std::size_t migrate(ParticleFields& particles, const Decomposition& decomposition, const Communicator& comm)
{
    const auto ranks = static_cast<std::size_t>(comm.size());
    const auto& x = particles.position();
    std::vector<std::vector<std::size_t>> leaving(ranks);
    std::vector<bool> leaves(particles.size(), false);
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const int owner = decomposition.owner(x[i]);
        if (owner != comm.rank()) {
            leaving[static_cast<std::size_t>(owner)].push_back(i);
            leaves[i] = true;
        }
    }
    std::vector<Buffer> buffers(ranks);
    std::size_t left = 0;
    for (std::size_t r = 0; r < ranks; ++r) {
        if (static_cast<int>(r) != comm.rank()) {
            appendParticles(buffers[r], particles, leaving[r]);
            left += leaving[r].size();
        }
    }
    const std::vector<Buffer> received = comm.exchange(std::move(buffers));
    if (left > 0) {
        particles.removeIf(leaves);
    }
    for (std::size_t r = 0; r < ranks; ++r) {
        if (static_cast<int>(r) != comm.rank()) {
            BufferReader reader(received[r]);
            readParticles(reader, particles);
        }
    }
    return left;
}

} // namespace mps::parallel
