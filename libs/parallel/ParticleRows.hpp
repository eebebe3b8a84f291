#pragma once
// Description
//     Particles as bytes, to send to another process: some rows of every field of a
//     ParticleFields (or of chosen fields only), in the fields' registration order. The
//     full form starts with the fields' names and kinds, and reading it checks that they
//     match the receiver's, so two processes whose models registered different fields
//     stop with an error instead of mixing them up.

#include "core/ParticleFields.hpp"
#include "parallel/Communicator.hpp"

#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace mps::parallel {

// Values sent as their bytes: plain ones, and Vector (three doubles; Eigen declares its own
// copy operations, so the standard trait does not say so).
template <class T> constexpr bool sentAsBytes = std::is_trivially_copyable_v<T> || std::is_same_v<T, Vector>;

// Appends the bytes of plain values.
template <class T> void appendBytes(Buffer& buffer, std::span<const T> values)
{
    static_assert(sentAsBytes<T>);
    const std::size_t at = buffer.size();
    buffer.resize(at + values.size_bytes());
    if (!values.empty()) {
        std::memcpy(buffer.data() + at, static_cast<const void*>(values.data()), values.size_bytes());
    }
}

// Reads plain values from a buffer, in the order they were appended.
class BufferReader {
public:
    explicit BufferReader(const Buffer& buffer) : buffer_(buffer) {}
    template <class T> void read(std::span<T> values)
    {
        static_assert(sentAsBytes<T>);
        if (at_ + values.size_bytes() > buffer_.size()) {
            throw Error("a message from another process is shorter than its contents (" +
                        std::to_string(buffer_.size()) + " bytes)");
        }
        if (!values.empty()) {
            std::memcpy(static_cast<void*>(values.data()), buffer_.data() + at_, values.size_bytes());
        }
        at_ += values.size_bytes();
    }
    template <class T> T read()
    {
        T value;
        read(std::span<T>(&value, 1));
        return value;
    }
    bool done() const { return at_ == buffer_.size(); }

private:
    const Buffer& buffer_;
    std::size_t at_ = 0;
};

// The bytes of plain values, as a buffer of their own.
template <class T> Buffer bytesOf(std::span<const T> values)
{
    Buffer buffer;
    appendBytes(buffer, values);
    return buffer;
}

// The values of buffers of plain values (bytesOf()), one buffer after another: what every
// process sent, in rank order, after Communicator::allGather or gatherToMaster.
template <class T> std::vector<T> joined(const std::vector<Buffer>& parts)
{
    std::vector<T> values;
    for (const Buffer& part : parts) {
        const std::size_t at = values.size();
        values.resize(at + part.size() / sizeof(T));
        BufferReader(part).read(std::span<T>(values).subspan(at));
    }
    return values;
}

// The names and kinds of every field, then the rows `rows` of each.
void appendParticles(Buffer& buffer, const ParticleFields& particles, std::span<const std::size_t> rows);
// Appends to `particles` the particles of a buffer written by appendParticles; returns how
// many. The fields must be those of `particles`, in its order.
std::size_t readParticles(BufferReader& reader, ParticleFields& particles);

// The rows `rows` of the fields `names` only.
void appendFieldRows(Buffer& buffer, const ParticleFields& particles, std::span<const std::string> names,
                     std::span<const std::size_t> rows);
// Overwrites the rows [first, first + count) of the fields `names` from such a buffer.
void readFieldRows(BufferReader& reader, ParticleFields& particles, std::span<const std::string> names,
                   std::size_t first, std::size_t count);

} // namespace mps::parallel
