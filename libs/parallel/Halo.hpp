#pragma once
// Description
//     The halo of a process: copies of the particles other processes own that lie within
//     `width` of its subdomain (the largest support radius and a margin for the motion
//     until the next build), appended after its own particles, by owner rank. With them
//     every operator, the neighbour search and the pressure rows of the owned particles
//     see the whole neighbourhood, as on one process. build() sends every field of those
//     particles; update() sends chosen fields of the same particles again after a stage
//     changed them on their owners (the lists stay as built); drop() removes the copies.
//     The owned particles must all lie in the process's subdomain (migrate() first).
//
// Usage
//     migrate(particles, decomposition, comm);
//     Halo halo;
//     halo.build(particles, decomposition, width, comm);   // particles: owned, then halo
//     ... a stage changes U and position of the owned particles ...
//     halo.update(particles, {"position", "U"});
//     halo.drop(particles);

#include "core/ParticleFields.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/ParticleRows.hpp"

#include <initializer_list>
#include <string>
#include <vector>

namespace mps::parallel {

class Halo {
public:
    // Appends the halo to `particles`, which hold this process's own particles only.
    void build(ParticleFields& particles, const Decomposition& decomposition, scalar width,
               const Communicator& comm);
    // Sends the owners' values of these fields to their copies.
    void update(ParticleFields& particles, const std::vector<std::string>& fields) const;
    // The same for an array beside the fields, one value per particle (owned, then halo).
    template <class T> void update(std::vector<T>& values) const;
    // Removes the copies: `particles` holds this process's own particles again.
    void drop(ParticleFields& particles) const;

    std::size_t owned() const { return owned_; }
    std::size_t copies() const { return copies_; }
    // The particles sent to other processes at the build (a particle near two sends twice).
    std::size_t sent() const;

private:
    template <class Pack, class Unpack> void exchange(Pack pack, Unpack unpack) const;

    const Communicator* comm_ = nullptr;
    std::size_t owned_ = 0;
    std::size_t copies_ = 0;
    std::vector<std::vector<std::size_t>> sendRows_;  // by rank: own particles it gets copies of
    std::vector<std::size_t> receiveStart_;           // by rank: where its copies start; one past the end last
};

// Sends each particle to the process whose subdomain holds its position and appends the
// particles received; `particles` holds own particles only (no halo). Keeps the order of
// those that stay. Returns how many left this process.
std::size_t migrate(ParticleFields& particles, const Decomposition& decomposition, const Communicator& comm);

// ---------------------------------------------------------------------------------------

template <class Pack, class Unpack> void Halo::exchange(Pack pack, Unpack unpack) const
{
    std::vector<Buffer> buffers(sendRows_.size());
    for (std::size_t r = 0; r < sendRows_.size(); ++r) {
        if (!sendRows_[r].empty()) {
            pack(buffers[r], sendRows_[r]);
        }
    }
    const std::vector<Buffer> received = comm_->exchange(std::move(buffers));
    for (std::size_t r = 0; r < received.size(); ++r) {
        const std::size_t count = receiveStart_[r + 1] - receiveStart_[r];
        if (count > 0) {
            BufferReader reader(received[r]);
            unpack(reader, receiveStart_[r], count);
            if (!reader.done()) {
                throw Error("a halo message from process " + std::to_string(r) + " is longer than its contents");
            }
        }
    }
}

template <class T> void Halo::update(std::vector<T>& values) const
{
    exchange(
        [&](Buffer& buffer, const std::vector<std::size_t>& rows) {
            std::vector<T> selected;
            selected.reserve(rows.size());
            for (const std::size_t i : rows) {
                selected.push_back(values[i]);
            }
            appendBytes(buffer, std::span<const T>(selected));
        },
        [&](BufferReader& reader, std::size_t first, std::size_t count) {
            reader.read(std::span<T>(values).subspan(first, count));
        });
}

} // namespace mps::parallel
