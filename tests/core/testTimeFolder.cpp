#include "core/TimeFolder.hpp"

#include "testCaseScratchFolder.hpp"

#include <catch2/catch.hpp>

#include <unistd.h>

using namespace mps;
namespace fs = std::filesystem;

namespace {

ParticleFields someParticles(std::size_t count, double seed)
{
    ParticleFields fields(count);
    auto& density = fields.add<scalar>("numberDensity");
    auto& neighbours = fields.add<label>("neighbourCount");
    for (std::size_t i = 0; i < count; ++i) {
        const double x = seed + 0.1 * static_cast<double>(i);
        fields.position()[i] = Vector(x, x / 3, 0);
        fields.U()[i] = Vector(1.0 / (x + 1), 0, 0);
        fields.p()[i] = x * x;
        fields.type()[i] = static_cast<label>(i % 2);
        density[i] = 6.5397 - x;
        neighbours[i] = static_cast<label>(i * 3);
    }
    return fields;
}

// Every entry of the case folder, hidden ones included.
std::vector<std::string> listing(const fs::path& folder)
{
    std::vector<std::string> names;
    for (const auto& item : fs::directory_iterator(folder)) {
        names.push_back(item.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::vector<std::string> sorted(std::vector<std::string> names)
{
    std::sort(names.begin(), names.end());
    return names;
}

// Same fields and values; the registration order of files read back is their own (see below).
void checkSame(const ParticleFields& a, const ParticleFields& b)
{
    REQUIRE(sorted(a.names()) == sorted(b.names()));
    REQUIRE(a.size() == b.size());
    for (const auto& name : a.names()) {
        INFO(name);
        std::visit([&](const auto& values) { CHECK(values == std::get<std::decay_t<decltype(values)>>(b.data(name))); },
                   a.data(name));
    }
}

Dictionary uniformTimeOf(scalar value, label index)
{
    Dictionary time("time");
    time.set("value", value);
    time.set("name", std::string("0.5"));
    time.set("index", index);
    return time;
}

} // namespace

TEST_CASE("a time folder round-trips all fields and uniform/time", "[TimeFolder]")
{
    const test::ScratchFolder scratch("timefolder-roundtrip");
    const Case simulationCase(scratch.path());
    const ParticleFields fields = someParticles(40, 0.25);

    for (const WriteFormat format : {WriteFormat::ascii, WriteFormat::binary}) {
        writeTimeFolder(simulationCase, "0.5", fields, uniformTimeOf(0.5, 17), {format, 17});
        CHECK(listing(scratch.path()) == std::vector<std::string>{"0.5"});  // no temporary left
        CHECK(listing(scratch.path() / "0.5") ==
              std::vector<std::string>{"U", "neighbourCount", "numberDensity", "p", "position", "type", "uniform"});
        // Read fields come back with the basic four first, the others by name.
        const ParticleFields read = readTimeFolder(simulationCase, "0.5");
        checkSame(read, fields);
        CHECK(read.names() ==
              std::vector<std::string>{"position", "U", "p", "type", "neighbourCount", "numberDensity"});

        const Dictionary time = readUniformTime(simulationCase, "0.5");
        CHECK(time.get<scalar>("value") == 0.5);
        CHECK(time.get<label>("index") == 17);
    }
    CHECK(simulationCase.times().size() == 1);
}

TEST_CASE("writing over a time folder replaces it", "[TimeFolder]")
{
    const test::ScratchFolder scratch("timefolder-replace");
    const Case simulationCase(scratch.path());
    ParticleFields first = someParticles(10, 0);
    first.add<scalar>("onlyInTheFirstWrite", 1);
    writeTimeFolder(simulationCase, "1", first, uniformTimeOf(1, 1), {});
    test::writeText(scratch.path() / "1" / "notes", "a stray file");

    const ParticleFields second = someParticles(25, 3);
    writeTimeFolder(simulationCase, "1", second, Dictionary(), {WriteFormat::binary, 17});
    CHECK(listing(scratch.path()) == std::vector<std::string>{"1"});
    CHECK_FALSE(fs::exists(scratch.path() / "1" / "onlyInTheFirstWrite"));
    CHECK_FALSE(fs::exists(scratch.path() / "1" / "notes"));
    CHECK_FALSE(fs::exists(scratch.path() / "1" / "uniform"));
    checkSame(readTimeFolder(simulationCase, "1"), second);
    CHECK(readUniformTime(simulationCase, "1").empty());
}

TEST_CASE("a failed write leaves the existing time folder intact", "[TimeFolder]")
{
    const test::ScratchFolder scratch("timefolder-failure");
    const Case simulationCase(scratch.path());
    const ParticleFields original = someParticles(12, 1);
    writeTimeFolder(simulationCase, "2", original, uniformTimeOf(2, 4), {WriteFormat::ascii, 17});

    // Fails after some files are written: no file system accepts a 300-character name.
    ParticleFields failing = someParticles(30, 9);
    failing.add<scalar>(std::string(300, 'x'));
    CHECK_THROWS_WITH(writeTimeFolder(simulationCase, "2", failing, Dictionary(), {}),
                      Catch::StartsWith("cannot write time folder '" + (scratch.path() / "2").string() +
                                        "': cannot write field file '" + (scratch.path() / ".2.writing").string()));
    CHECK(listing(scratch.path()) == std::vector<std::string>{"2"});
    checkSame(readTimeFolder(simulationCase, "2"), original);
    CHECK(readUniformTime(simulationCase, "2").get<label>("index") == 4);

    // A leftover temporary folder of an interrupted run is neither a time nor in the way.
    fs::create_directories(scratch.path() / ".3.writing" / "junk");
    CHECK(simulationCase.times().size() == 1);
    writeTimeFolder(simulationCase, "3", original, Dictionary(), {});
    CHECK(listing(scratch.path()) == std::vector<std::string>{"2", "3"});

    // A case folder nobody may write to (root may, so this part needs an ordinary user).
    if (::geteuid() != 0) {
        fs::permissions(scratch.path(), fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                        fs::perm_options::remove);
        CHECK_THROWS_WITH(writeTimeFolder(simulationCase, "2", failing, Dictionary(), {}),
                          Catch::Contains("cannot create '" + (scratch.path() / ".2.writing").string()));
        fs::permissions(scratch.path(), fs::perms::owner_write, fs::perm_options::add);
        checkSame(readTimeFolder(simulationCase, "2"), original);
    }
}

TEST_CASE("bad names are refused before anything is written", "[TimeFolder]")
{
    const test::ScratchFolder scratch("timefolder-names");
    const Case simulationCase(scratch.path());
    ParticleFields fields(2);
    CHECK_THROWS_WITH(writeTimeFolder(simulationCase, "", fields, Dictionary(), {}),
                      "'' is not a valid time folder name");
    CHECK_THROWS_WITH(writeTimeFolder(simulationCase, "../0", fields, Dictionary(), {}),
                      "'../0' is not a valid time folder name");
    fields.add<scalar>("uniform");
    CHECK_THROWS_WITH(writeTimeFolder(simulationCase, "0", fields, Dictionary(), {}),
                      "cannot write particle field 'uniform' into time folder '" + (scratch.path() / "0").string() +
                          "': a field name must be a plain file name, not hidden and not 'uniform'");
    CHECK(listing(scratch.path()).empty());
}

TEST_CASE("reading a time folder checks its fields", "[TimeFolder]")
{
    const test::ScratchFolder scratch("timefolder-read");
    const Case simulationCase(scratch.path());
    const fs::path folder = scratch.path() / "0";
    writeTimeFolder(simulationCase, "0", someParticles(8, 0), Dictionary(), {});

    // Files that are not field files are skipped.
    test::writeText(folder / "README", "not a field");
    fs::create_directories(folder / "lagrangian");
    CHECK(readTimeFolder(simulationCase, "0").size() == 8);

    writeFieldFile(folder / "numberDensity", "numberDensity", ScalarField(5, 1.0), WriteFormat::ascii, 6);
    CHECK_THROWS_WITH(readTimeFolder(simulationCase, "0"),
                      "time folder '" + folder.string() + "': field file 'numberDensity' has 5 values but 'U' has 8");

    fs::remove(folder / "numberDensity");
    fs::remove(folder / "type");
    CHECK_THROWS_WITH(readTimeFolder(simulationCase, "0"),
                      "time folder '" + folder.string() +
                          "' has no field file 'type' (every time folder needs position, U, p and type)");

    writeFieldFile(folder / "type", "type", ScalarField(8, 0.0), WriteFormat::ascii, 6);
    CHECK_THROWS_WITH(readTimeFolder(simulationCase, "0"),
                      "time folder '" + folder.string() +
                          "', field file 'type': particle field 'type' must be a label field, not a scalar field");

    CHECK_THROWS_WITH(readTimeFolder(simulationCase, "0.1"),
                      "time folder '" + (scratch.path() / "0.1").string() + "' does not exist");
    CHECK_THROWS_WITH(readUniformTime(simulationCase, "0.1"),
                      "time folder '" + (scratch.path() / "0.1").string() + "' does not exist");
    CHECK(readUniformTime(simulationCase, "0").empty());
}
