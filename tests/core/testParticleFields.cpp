#include "core/ParticleFields.hpp"

#include <catch2/catch.hpp>

#include <numeric>

using namespace mps;

namespace {

// Particle i gets values derived from i, so every reordering can be checked exactly.
ParticleFields numbered(std::size_t count, double offset = 0)
{
    ParticleFields fields(count);
    auto& age = fields.add<scalar>("age");
    for (std::size_t i = 0; i < count; ++i) {
        const double x = offset + static_cast<double>(i);
        fields.position()[i] = Vector(x, 2 * x, 0);
        fields.U()[i] = Vector(-x, 0, 1);
        fields.p()[i] = 10 * x;
        fields.type()[i] = static_cast<label>(i % 3);
        age[i] = x / 2;
    }
    return fields;
}

} // namespace

TEST_CASE("a particle set has the four basic fields", "[ParticleFields]")
{
    const ParticleFields fields(5);
    CHECK(fields.size() == 5);
    CHECK(fields.names() == std::vector<std::string>{"position", "U", "p", "type"});
    CHECK(fields.kind("position") == FieldKind::vector);
    CHECK(fields.kind("U") == FieldKind::vector);
    CHECK(fields.kind("p") == FieldKind::scalar);
    CHECK(fields.kind("type") == FieldKind::label);
    for (std::size_t i = 0; i < 5; ++i) {
        CHECK(fields.position()[i] == Vector::Zero());
        CHECK(fields.U()[i] == Vector::Zero());
        CHECK(fields.p()[i] == 0);
        CHECK(fields.isFluid(i));
    }
}

TEST_CASE("fields are registered by name and kind", "[ParticleFields]")
{
    ParticleFields fields(3);
    auto& n = fields.add<scalar>("numberDensity", 6.5);
    CHECK(n == std::vector<scalar>(3, 6.5));
    n[1] = 1;
    // Adding again returns the existing field untouched.
    CHECK(fields.add<scalar>("numberDensity", 0)[1] == 1);
    CHECK(fields.has("numberDensity"));
    CHECK_FALSE(fields.has("surface"));
    CHECK(fields.names().back() == "numberDensity");
    CHECK(kindOf(fields.data("numberDensity")) == FieldKind::scalar);
    CHECK(sizeOf(fields.data("numberDensity")) == 3);
    CHECK(std::string(kindName(FieldKind::label)) == "label");
    CHECK(fields.add<Vector>("gradient") == VectorField(3, Vector::Zero()));  // zero by default
    CHECK(fields.add<label>("cell") == LabelField(3, 0));

    CHECK_THROWS_WITH(fields.add<label>("numberDensity"),
                      "particle field 'numberDensity' is a scalar field, not a label field");
    CHECK_THROWS_WITH(fields.get<Vector>("p"), "particle field 'p' is a scalar field, not a vector field");
    CHECK_THROWS_WITH(fields.get<scalar>("surface"), "particle field 'surface' is not registered");
    CHECK_THROWS_WITH(fields.data("surface"), "particle field 'surface' is not registered");
}

TEST_CASE("a reference to a field stays valid while more fields are added", "[ParticleFields]")
{
    // Models hold a field while they register their own (rigidBodies reads `type` and
    // `shape` while it adds `position0`); the storage must not move the fields it has.
    ParticleFields fields = numbered(4);
    const std::vector<label>& types = fields.type();
    const std::vector<scalar>& age = fields.get<scalar>("age");
    for (int k = 0; k < 64; ++k) {
        fields.add<scalar>("extra" + std::to_string(k), k);
    }
    CHECK(&types == &fields.type());
    CHECK(&age == &fields.get<scalar>("age"));
    CHECK(types == LabelField{0, 1, 2, 0});
    CHECK(age[3] == 1.5);
}

TEST_CASE("resize keeps values and zero-fills new particles", "[ParticleFields]")
{
    ParticleFields fields = numbered(3);
    fields.add<label>("cell", 7);
    fields.resize(5);
    CHECK(fields.size() == 5);
    CHECK(fields.p()[2] == 20);
    CHECK(fields.p()[4] == 0);
    CHECK(fields.position()[3] == Vector::Zero());
    CHECK(fields.get<label>("cell")[4] == 0);
    CHECK(fields.get<label>("cell")[0] == 7);
    fields.resize(1);
    CHECK(fields.get<scalar>("age").size() == 1);
    CHECK(fields.U().size() == 1);
}

TEST_CASE("insert replaces or adds whole fields of the right length", "[ParticleFields]")
{
    ParticleFields fields(2);
    fields.insert("pressureGradient", VectorField{Vector(1, 2, 3), Vector(4, 5, 6)});
    CHECK(fields.get<Vector>("pressureGradient")[1] == Vector(4, 5, 6));
    fields.insert("p", ScalarField{1.5, 2.5});
    CHECK(fields.p() == ScalarField{1.5, 2.5});
    fields.insert("pressureGradient", LabelField{1, 2});  // a non-basic field may change kind
    CHECK(fields.kind("pressureGradient") == FieldKind::label);

    CHECK_THROWS_WITH(fields.insert("q", ScalarField{1, 2, 3}),
                      "particle field 'q' has 3 values, but the particle set has 2 particles");
    CHECK_THROWS_WITH(fields.insert("type", ScalarField{0, 1}),
                      "particle field 'type' must be a label field, not a scalar field");
}

TEST_CASE("erase removes registered fields but not the basic four", "[ParticleFields]")
{
    ParticleFields fields(2);
    fields.add<scalar>("age");
    fields.erase("age");
    CHECK_FALSE(fields.has("age"));
    for (const char* basic : {"position", "U", "p", "type"}) {
        CHECK_THROWS_WITH(fields.erase(basic), std::string("particle field '") + basic +
                                                   "' is one of the basic fields (position, U, p, type) "
                                                   "and cannot be erased");
    }
    CHECK_THROWS_WITH(fields.erase("age"), "particle field 'age' is not registered");
}

TEST_CASE("removeIf drops flagged particles from every field, keeping order", "[ParticleFields]")
{
    ParticleFields fields = numbered(6);
    fields.removeIf({true, false, false, true, false, true});
    REQUIRE(fields.size() == 3);
    const std::vector<double> kept{1, 2, 4};
    for (std::size_t i = 0; i < kept.size(); ++i) {
        CHECK(fields.position()[i] == Vector(kept[i], 2 * kept[i], 0));
        CHECK(fields.U()[i].x() == -kept[i]);
        CHECK(fields.p()[i] == 10 * kept[i]);
        CHECK(fields.type()[i] == static_cast<label>(kept[i]) % 3);
        CHECK(fields.get<scalar>("age")[i] == kept[i] / 2);
    }
    CHECK_THROWS_WITH(fields.removeIf({true}), "removeIf: 1 flags given for 3 particles");
}

TEST_CASE("permute reorders every field", "[ParticleFields]")
{
    ParticleFields fields = numbered(5);
    const std::vector<std::size_t> newToOld{4, 2, 0, 1, 3};
    fields.permute(newToOld);
    for (std::size_t i = 0; i < newToOld.size(); ++i) {
        const double old = static_cast<double>(newToOld[i]);
        CHECK(fields.position()[i] == Vector(old, 2 * old, 0));
        CHECK(fields.p()[i] == 10 * old);
        CHECK(fields.type()[i] == static_cast<label>(newToOld[i] % 3));
        CHECK(fields.get<scalar>("age")[i] == old / 2);
    }
    CHECK_THROWS_WITH(fields.permute({0, 1}), "permute: 2 indices given for 5 particles");
    CHECK_THROWS_WITH(fields.permute({0, 1, 2, 3, 5}), "permute: index 5 is out of range for 5 particles");
}

TEST_CASE("append concatenates sets with the same fields", "[ParticleFields]")
{
    ParticleFields fields = numbered(2);
    fields.append(numbered(3, 100));
    REQUIRE(fields.size() == 5);
    CHECK(fields.p() == ScalarField{0, 10, 1000, 1010, 1020});
    CHECK(fields.get<scalar>("age")[4] == 51);
    CHECK(fields.position()[2] == Vector(100, 200, 0));

    ParticleFields other(1);
    CHECK_THROWS_WITH(fields.append(other),
                      "append: the particle sets have different fields (5 and 4 fields)");
    other.add<label>("age");
    CHECK_THROWS_WITH(fields.append(other), "append: particle field 'age' is a scalar field here "
                                            "but a label field in the appended set");
    ParticleFields renamed(1);
    renamed.add<scalar>("birth");
    CHECK_THROWS_WITH(fields.append(renamed), "append: particle field 'age' is missing in the appended set");
    CHECK(fields.size() == 5);  // failed appends change nothing
    CHECK(fields.p().size() == 5);
}
