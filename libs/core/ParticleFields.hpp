#pragma once
// Description
//     Particle storage as structure of arrays: one contiguous array per named field.
//     Every set has `position` (vector), `U` (vector), `p` (scalar) and `type` (label);
//     models register further fields by name and kind, and I/O and VTK conversion loop
//     over the registry without knowing the physics. The dimension is not part of the
//     storage: vectors have three components, z = 0 in 2D. A reference to a field stays
//     valid while other fields are added (not when one is erased or the set is replaced).

#include "core/Error.hpp"
#include "core/Types.hpp"

#include <cstddef>
#include <deque>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace mps {

enum class ParticleType : label { fluid = 0, wall = 1, dummy = 2 };

enum class FieldKind { scalar, vector, label };

using ScalarField = std::vector<scalar>;
using VectorField = std::vector<Vector>;
using LabelField = std::vector<label>;
using FieldData = std::variant<ScalarField, VectorField, LabelField>;

FieldKind kindOf(const FieldData& data);
const char* kindName(FieldKind kind);  // "scalar", "vector", "label"
std::size_t sizeOf(const FieldData& data);

template <class T> constexpr FieldKind fieldKindOf();
template <> constexpr FieldKind fieldKindOf<scalar>() { return FieldKind::scalar; }
template <> constexpr FieldKind fieldKindOf<Vector>() { return FieldKind::vector; }
template <> constexpr FieldKind fieldKindOf<label>() { return FieldKind::label; }

// The value new particles get; `Vector{}` would leave Eigen's components uninitialised.
template <class T> T zeroValue()
{
    if constexpr (std::is_same_v<T, Vector>) {
        return Vector::Zero();
    } else {
        return T{0};
    }
}

class ParticleFields {
public:
    explicit ParticleFields(std::size_t count = 0);

    std::size_t size() const { return size_; }
    void resize(std::size_t count);  // every field; new particles get zero values

    std::vector<Vector>& position() { return get<Vector>("position"); }
    const std::vector<Vector>& position() const { return get<Vector>("position"); }
    std::vector<Vector>& U() { return get<Vector>("U"); }
    const std::vector<Vector>& U() const { return get<Vector>("U"); }
    std::vector<scalar>& p() { return get<scalar>("p"); }
    const std::vector<scalar>& p() const { return get<scalar>("p"); }
    std::vector<label>& type() { return get<label>("type"); }
    const std::vector<label>& type() const { return get<label>("type"); }

    bool isFluid(std::size_t i) const { return type()[i] == static_cast<label>(ParticleType::fluid); }

    // Registers a field (filled with `initial`), or returns the existing one of the same kind;
    // an existing field of another kind is an error naming both kinds.
    template <class T> std::vector<T>& add(const std::string& name, const T& initial = zeroValue<T>());
    // Throws an Error naming the field (and the kind found) when absent or of another kind.
    template <class T> std::vector<T>& get(const std::string& name);
    template <class T> const std::vector<T>& get(const std::string& name) const;

    bool has(const std::string& name) const;
    FieldKind kind(const std::string& name) const;
    const std::vector<std::string>& names() const { return names_; }  // registration order
    const FieldData& data(const std::string& name) const;
    FieldData& data(const std::string& name);
    // Adds or replaces a whole field; its length must equal size().
    void insert(const std::string& name, FieldData data);
    void erase(const std::string& name);  // the four basic fields cannot be erased

    // Removes the particles whose flag is true from every field, keeping the others' order.
    void removeIf(const std::vector<bool>& remove);
    // Reorders every field: new particle i is old particle newToOld[i].
    void permute(const std::vector<std::size_t>& newToOld);
    // Appends all particles of `other`, which must have the same fields.
    void append(const ParticleFields& other);

private:
    std::size_t indexOf(const std::string& name) const;  // names_.size() when absent

    std::size_t size_ = 0;
    std::vector<std::string> names_;
    std::deque<FieldData> fields_;  // a deque: adding a field leaves references to the others valid
};

// ---------------------------------------------------------------------------------------

template <class T> std::vector<T>& ParticleFields::add(const std::string& name, const T& initial)
{
    const std::size_t index = indexOf(name);
    if (index == names_.size()) {
        names_.push_back(name);
        fields_.emplace_back(std::vector<T>(size_, initial));
        return std::get<std::vector<T>>(fields_.back());
    }
    return get<T>(name);
}

template <class T> std::vector<T>& ParticleFields::get(const std::string& name)
{
    return const_cast<std::vector<T>&>(static_cast<const ParticleFields&>(*this).get<T>(name));
}

template <class T> const std::vector<T>& ParticleFields::get(const std::string& name) const
{
    const std::size_t index = indexOf(name);
    if (index == names_.size()) {
        throw Error("particle field '" + name + "' is not registered");
    }
    if (const auto* values = std::get_if<std::vector<T>>(&fields_[index])) {
        return *values;
    }
    throw Error("particle field '" + name + "' is a " + kindName(kindOf(fields_[index])) +
                " field, not a " + kindName(fieldKindOf<T>()) + " field");
}

} // namespace mps
