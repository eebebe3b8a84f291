#include "core/ParticleFields.hpp"

#include <algorithm>
#include <array>
#include <string_view>
#include <type_traits>

namespace mps {

namespace {

// The fields every particle set has; their kinds are fixed because every tool relies on them.
struct BasicField {
    std::string_view name;
    FieldKind kind;
};
constexpr std::array<BasicField, 4> basicFields{{
    {"position", FieldKind::vector},
    {"U", FieldKind::vector},
    {"p", FieldKind::scalar},
    {"type", FieldKind::label},
}};

const BasicField* findBasicField(std::string_view name)
{
    for (const auto& field : basicFields) {
        if (field.name == name) {
            return &field;
        }
    }
    return nullptr;
}

} // namespace

FieldKind kindOf(const FieldData& data)
{
    switch (data.index()) {
    case 0: return FieldKind::scalar;
    case 1: return FieldKind::vector;
    default: return FieldKind::label;
    }
}

const char* kindName(FieldKind kind)
{
    switch (kind) {
    case FieldKind::scalar: return "scalar";
    case FieldKind::vector: return "vector";
    case FieldKind::label: return "label";
    }
    return "unknown";
}

std::size_t sizeOf(const FieldData& data)
{
    return std::visit([](const auto& values) { return values.size(); }, data);
}

ParticleFields::ParticleFields(std::size_t count) : size_(count)
{
    add<Vector>("position");
    add<Vector>("U");
    add<scalar>("p");
    add<label>("type", static_cast<label>(ParticleType::fluid));
}

std::size_t ParticleFields::indexOf(const std::string& name) const
{
    return static_cast<std::size_t>(std::find(names_.begin(), names_.end(), name) - names_.begin());
}

void ParticleFields::resize(std::size_t count)
{
    for (auto& field : fields_) {
        std::visit(
            [count](auto& values) {
                using Value = typename std::decay_t<decltype(values)>::value_type;
                values.resize(count, zeroValue<Value>());
            },
            field);
    }
    size_ = count;
}

bool ParticleFields::has(const std::string& name) const
{
    return indexOf(name) != names_.size();
}

FieldKind ParticleFields::kind(const std::string& name) const
{
    return kindOf(data(name));
}

const FieldData& ParticleFields::data(const std::string& name) const
{
    const std::size_t index = indexOf(name);
    if (index == names_.size()) {
        throw Error("particle field '" + name + "' is not registered");
    }
    return fields_[index];
}

FieldData& ParticleFields::data(const std::string& name)
{
    return const_cast<FieldData&>(static_cast<const ParticleFields&>(*this).data(name));
}

void ParticleFields::insert(const std::string& name, FieldData data)
{
    if (sizeOf(data) != size_) {
        throw Error("particle field '" + name + "' has " + std::to_string(sizeOf(data)) +
                    " values, but the particle set has " + std::to_string(size_) + " particles");
    }
    if (const auto* basic = findBasicField(name); basic && basic->kind != kindOf(data)) {
        throw Error("particle field '" + name + "' must be a " + kindName(basic->kind) +
                    " field, not a " + kindName(kindOf(data)) + " field");
    }
    const std::size_t index = indexOf(name);
    if (index == names_.size()) {
        names_.push_back(name);
        fields_.push_back(std::move(data));
    } else {
        fields_[index] = std::move(data);
    }
}

void ParticleFields::erase(const std::string& name)
{
    if (findBasicField(name)) {
        throw Error("particle field '" + name + "' is one of the basic fields "
                    "(position, U, p, type) and cannot be erased");
    }
    const std::size_t index = indexOf(name);
    if (index == names_.size()) {
        throw Error("particle field '" + name + "' is not registered");
    }
    names_.erase(names_.begin() + static_cast<std::ptrdiff_t>(index));
    fields_.erase(fields_.begin() + static_cast<std::ptrdiff_t>(index));
}

void ParticleFields::removeIf(const std::vector<bool>& remove)
{
    if (remove.size() != size_) {
        throw Error("removeIf: " + std::to_string(remove.size()) + " flags given for " +
                    std::to_string(size_) + " particles");
    }
    std::size_t kept = 0;
    for (auto& field : fields_) {
        std::visit(
            [&](auto& values) {
                std::size_t out = 0;
                for (std::size_t i = 0; i < values.size(); ++i) {
                    if (!remove[i]) {
                        values[out++] = values[i];
                    }
                }
                values.resize(out);
                kept = out;
            },
            field);
    }
    size_ = kept;
}

void ParticleFields::permute(const std::vector<std::size_t>& newToOld)
{
    if (newToOld.size() != size_) {
        throw Error("permute: " + std::to_string(newToOld.size()) + " indices given for " +
                    std::to_string(size_) + " particles");
    }
    for (const std::size_t old : newToOld) {
        if (old >= size_) {
            throw Error("permute: index " + std::to_string(old) + " is out of range for " +
                        std::to_string(size_) + " particles");
        }
    }
    for (auto& field : fields_) {
        std::visit(
            [&](auto& values) {
                std::decay_t<decltype(values)> reordered(values.size());
                for (std::size_t i = 0; i < newToOld.size(); ++i) {
                    reordered[i] = values[newToOld[i]];
                }
                values.swap(reordered);
            },
            field);
    }
}

void ParticleFields::append(const ParticleFields& other)
{
    // Check everything before changing anything, so a failed append leaves the set as it was.
    if (other.names_.size() != names_.size()) {
        throw Error("append: the particle sets have different fields (" +
                    std::to_string(names_.size()) + " and " + std::to_string(other.names_.size()) +
                    " fields)");
    }
    for (std::size_t i = 0; i < names_.size(); ++i) {
        const std::size_t j = other.indexOf(names_[i]);
        if (j == other.names_.size()) {
            throw Error("append: particle field '" + names_[i] + "' is missing in the appended set");
        }
        if (other.fields_[j].index() != fields_[i].index()) {
            throw Error("append: particle field '" + names_[i] + "' is a " +
                        kindName(kindOf(fields_[i])) + " field here but a " +
                        kindName(kindOf(other.fields_[j])) + " field in the appended set");
        }
    }
    for (std::size_t i = 0; i < names_.size(); ++i) {
        const FieldData& source = other.fields_[other.indexOf(names_[i])];
        std::visit(
            [&](auto& values) {
                const auto& extra = std::get<std::decay_t<decltype(values)>>(source);
                values.insert(values.end(), extra.begin(), extra.end());
            },
            fields_[i]);
    }
    size_ += other.size_;
}

} // namespace mps
