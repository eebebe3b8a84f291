// Particles over processes: migration sends each particle to the subdomain that holds it
// and loses none, the halo holds exactly the other processes' particles within its width
// (against a brute-force count over all particles), and updates carry the owners' values.
// Run on one process and, by ctest, on two (mpirun); every rank builds the same lattice.
#include "parallel/Halo.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <set>

using namespace mps;
using parallel::Communicator;
using parallel::Decomposition;

namespace {

const Communicator& processes()
{
    return Communicator::available() ? Communicator::world() : Communicator::self();
}

const scalar l0 = 0.01;

// A 40 x 20 block of fluid on a floor of walls, ids in field "id": the same on every rank.
ParticleFields block()
{
    ParticleFields particles;
    for (int j = -1; j < 20; ++j) {
        for (int i = 0; i < 40; ++i) {
            const std::size_t n = particles.size();
            particles.resize(n + 1);
            particles.position()[n] = Vector((i + 0.5) * l0, (j + 0.5) * l0, 0);
            particles.type()[n] = j < 0 ? 1 : 0;
        }
    }
    auto& id = particles.add<label>("id");
    std::iota(id.begin(), id.end(), label{0});
    return particles;
}

// This rank's share of `all`.
ParticleFields owned(const ParticleFields& all, const Decomposition& decomposition, int rank)
{
    ParticleFields mine = all;
    std::vector<bool> other(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        other[i] = decomposition.owner(all.position()[i]) != rank;
    }
    mine.removeIf(other);
    return mine;
}

// Every rank's ids of [first, last) on the master, sorted; empty elsewhere.
std::vector<label> allIds(const ParticleFields& particles, std::size_t first, std::size_t last, const Communicator& comm)
{
    const auto& id = particles.get<label>("id");
    std::vector<label> ids = parallel::joined<label>(
        comm.gatherToMaster(parallel::bytesOf(std::span<const label>(id.data() + first, last - first))));
    std::sort(ids.begin(), ids.end());
    return ids;
}

} // namespace

TEST_CASE("migration sends each particle to its subdomain and loses or doubles none", "[parallel][halo]")
{
    const Communicator& comm = processes();
    const ParticleFields all = block();
    const Decomposition decomposition = Decomposition::recursiveBisection(all.position(), comm.size(), 2);
    ParticleFields particles = owned(all, decomposition, comm.rank());
    CHECK(parallel::migrate(particles, decomposition, comm) == 0);

    // A flow to the right by 7 l0 a step, wrapping at the end: particles cross the cut every step.
    for (int step = 0; step < 12; ++step) {
        for (Vector& x : particles.position()) {
            if (x.y() > 0) {
                x.x() = std::fmod(x.x() + 7 * l0, 40 * l0);
            }
        }
        parallel::migrate(particles, decomposition, comm);
        for (const Vector& x : particles.position()) {
            REQUIRE(decomposition.owner(x) == comm.rank());
        }
        const std::vector<label> ids = allIds(particles, 0, particles.size(), comm);
        if (comm.master()) {
            std::vector<label> expected(all.size());
            std::iota(expected.begin(), expected.end(), label{0});
            REQUIRE(ids == expected);
        }
    }
    // The fields travel with their particles: the walls are still the walls.
    for (std::size_t i = 0; i < particles.size(); ++i) {
        REQUIRE(particles.type()[i] == (particles.position()[i].y() < 0 ? 1 : 0));
    }
}

TEST_CASE("the halo holds the other subdomains' particles within its width, and their values", "[parallel][halo]")
{
    const Communicator& comm = processes();
    const ParticleFields all = block();
    const scalar width = 3.1 * l0 + 0.3 * l0;
    for (const bool bisection : {true, false}) {
        const Decomposition decomposition =
            bisection ? Decomposition::recursiveBisection(all.position(), comm.size(), 2)
                      : Decomposition::simple(Bounds{Vector(0, -l0, 0), Vector(40 * l0, 20 * l0, 0)}, {1, comm.size(), 1});
        ParticleFields particles = owned(all, decomposition, comm.rank());
        const std::size_t own = particles.size();
        parallel::Halo halo;
        halo.build(particles, decomposition, width, comm);
        REQUIRE(halo.owned() == own);

        // Brute force over all particles: those of other subdomains within the width of this one.
        std::set<label> expected;
        for (std::size_t i = 0; i < all.size(); ++i) {
            const Vector& x = all.position()[i];
            if (decomposition.owner(x) != comm.rank() && decomposition.near(comm.rank(), x, width)) {
                expected.insert(all.get<label>("id")[i]);
            }
        }
        const auto& id = particles.get<label>("id");
        const std::set<label> copies(id.begin() + static_cast<std::ptrdiff_t>(own), id.end());
        CHECK(copies == expected);
        CHECK(halo.copies() == expected.size());
        for (std::size_t i = own; i < particles.size(); ++i) {
            REQUIRE(particles.position()[i] == all.position()[static_cast<std::size_t>(id[i])]);
        }
        if (comm.size() == 1) {
            CHECK(halo.copies() == 0);
        } else {
            CHECK(halo.copies() > 0);
        }

        // Owners change U and p; an update of those fields carries them to the copies only.
        for (std::size_t i = 0; i < own; ++i) {
            particles.U()[i] = Vector(static_cast<scalar>(id[i]), 1, 0);
            particles.p()[i] = 2.0 * static_cast<scalar>(id[i]);
        }
        halo.update(particles, {"U", "p"});
        std::vector<std::uint8_t> flags(particles.size(), 0);
        for (std::size_t i = 0; i < own; ++i) {
            flags[i] = static_cast<std::uint8_t>(id[i] % 7);
        }
        halo.update(flags);
        for (std::size_t i = own; i < particles.size(); ++i) {
            REQUIRE(particles.U()[i] == Vector(static_cast<scalar>(id[i]), 1, 0));
            REQUIRE(particles.p()[i] == 2.0 * static_cast<scalar>(id[i]));
            REQUIRE(flags[i] == id[i] % 7);
        }
        halo.drop(particles);
        CHECK(particles.size() == own);
    }
}

TEST_CASE("processes that registered different fields stop with an error naming the field", "[parallel][halo]")
{
    ParticleFields sender = block();
    sender.add<scalar>("nPrevious");
    ParticleFields receiver = block();
    receiver.add<Vector>("nPrevious");
    parallel::Buffer buffer;
    const std::vector<std::size_t> rows{0, 1};
    parallel::appendParticles(buffer, sender, rows);
    parallel::BufferReader reader(buffer);
    CHECK_THROWS_WITH(parallel::readParticles(reader, receiver),
                      Catch::Contains("the scalar field 'nPrevious' where this one has the vector field 'nPrevious'"));
}
