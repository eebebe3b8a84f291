#include "parallel/ParticleRows.hpp"

#include <variant>

namespace mps::parallel {

namespace {

template <class T> void appendRows(Buffer& buffer, const std::vector<T>& values, std::span<const std::size_t> rows)
{
    std::vector<T> selected;
    selected.reserve(rows.size());
    for (const std::size_t i : rows) {
        selected.push_back(values[i]);
    }
    appendBytes(buffer, std::span<const T>(selected));
}

void appendRows(Buffer& buffer, const FieldData& data, std::span<const std::size_t> rows)
{
    std::visit([&](const auto& values) { appendRows(buffer, values, rows); }, data);
}

void readRows(BufferReader& reader, FieldData& data, std::size_t first, std::size_t count)
{
    std::visit([&](auto& values) { reader.read(std::span(values).subspan(first, count)); }, data);
}

} // namespace

void appendParticles(Buffer& buffer, const ParticleFields& particles, std::span<const std::size_t> rows)
{
    const std::vector<std::string>& names = particles.names();
    const std::uint64_t header[2] = {names.size(), rows.size()};
    appendBytes(buffer, std::span<const std::uint64_t>(header));
    for (const std::string& name : names) {
        const std::uint64_t length = name.size();
        appendBytes(buffer, std::span<const std::uint64_t>(&length, 1));
        appendBytes(buffer, std::span<const char>(name.data(), name.size()));
        const auto kind = static_cast<std::uint8_t>(particles.kind(name));
        appendBytes(buffer, std::span<const std::uint8_t>(&kind, 1));
    }
    for (const std::string& name : names) {
        appendRows(buffer, particles.data(name), rows);
    }
}

std::size_t readParticles(BufferReader& reader, ParticleFields& particles)
{
    const auto fieldCount = reader.read<std::uint64_t>();
    const auto count = static_cast<std::size_t>(reader.read<std::uint64_t>());
    const std::vector<std::string>& names = particles.names();
    if (fieldCount != names.size()) {
        throw Error("another process sent particles with " + std::to_string(fieldCount) + " fields, this one has " +
                    std::to_string(names.size()) + ": the processes must register the same fields");
    }
    for (const std::string& name : names) {
        std::string sent(static_cast<std::size_t>(reader.read<std::uint64_t>()), ' ');
        reader.read(std::span<char>(sent.data(), sent.size()));
        const auto kind = static_cast<FieldKind>(reader.read<std::uint8_t>());
        if (sent != name || kind != particles.kind(name)) {
            throw Error("another process sent the " + std::string(kindName(kind)) + " field '" + sent +
                        "' where this one has the " + kindName(particles.kind(name)) + " field '" + name + "'");
        }
    }
    const std::size_t first = particles.size();
    particles.resize(first + count);
    for (const std::string& name : names) {
        readRows(reader, particles.data(name), first, count);
    }
    return count;
}

void appendFieldRows(Buffer& buffer, const ParticleFields& particles, std::span<const std::string> names,
                     std::span<const std::size_t> rows)
{
    for (const std::string& name : names) {
        appendRows(buffer, particles.data(name), rows);
    }
}

void readFieldRows(BufferReader& reader, ParticleFields& particles, std::span<const std::string> names,
                   std::size_t first, std::size_t count)
{
    for (const std::string& name : names) {
        readRows(reader, particles.data(name), first, count);
    }
}

} // namespace mps::parallel
