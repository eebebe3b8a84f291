#include "core/FieldFile.hpp"

#include "core/Dictionary.hpp"

#include "testCaseScratchFolder.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstring>
#include <limits>
#include <random>

using namespace mps;
namespace fs = std::filesystem;

namespace {

// Values that need all 17 digits, plus extremes, so a lossy writer cannot pass.
ScalarField awkwardScalars(std::size_t count)
{
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> uniform(-1, 1);
    ScalarField values{0.0, -0.0, 0.1, 1.0 / 3, 1e-300, -1.7976931348623157e308, 4.9e-324,
                       std::numeric_limits<double>::epsilon(), 12345.678901234567};
    while (values.size() < count) {
        values.push_back(uniform(random) * std::pow(10.0, static_cast<int>(values.size() % 40) - 20));
    }
    values.resize(count);
    return values;
}

VectorField awkwardVectors(std::size_t count)
{
    const ScalarField s = awkwardScalars(3 * count + 2);
    VectorField values;
    for (std::size_t i = 0; i < count; ++i) {
        values.emplace_back(s[3 * i], s[3 * i + 1], s[3 * i + 2]);
    }
    return values;
}

LabelField awkwardLabels(std::size_t count)
{
    LabelField values{0, 1, 2, -1, std::numeric_limits<label>::max(), std::numeric_limits<label>::min()};
    for (label i = 0; values.size() < count; ++i) {
        values.push_back(i * 7919 - 300);
    }
    values.resize(count);
    return values;
}

// Bit-exact comparison: == would accept -0.0 for 0.0.
template <class T> bool sameBits(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool sameBits(const FieldData& a, const FieldData& b)
{
    if (a.index() != b.index()) {
        return false;
    }
    return std::visit([&](const auto& values) { return sameBits(values, std::get<std::decay_t<decltype(values)>>(b)); },
                      a);
}

std::string errorOf(const fs::path& file)
{
    try {
        readFieldFile(file);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("field files round-trip bit-exactly", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-roundtrip");
    const std::vector<std::pair<std::string, FieldData>> fields{
        {"p", awkwardScalars(1000)}, {"U", awkwardVectors(500)}, {"type", awkwardLabels(300)},
        {"empty", ScalarField{}},    {"one", VectorField{Vector(1, 2, 3)}}};
    for (const auto& [name, data] : fields) {
        for (const WriteFormat format : {WriteFormat::ascii, WriteFormat::binary}) {
            const fs::path file = scratch.path() / (name + (format == WriteFormat::ascii ? ".ascii" : ".binary"));
            writeFieldFile(file, name, data, format, 17);
            INFO(file);
            CHECK(isFieldFile(file));
            CHECK(sameBits(readFieldFile(file), data));
        }
    }
}

TEST_CASE("ascii field files are written one value per line at the given precision", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-layout");
    const fs::path file = scratch.path() / "U";
    writeFieldFile(file, "U", VectorField{Vector(0.1, 1.0 / 3, 0), Vector(-2, 1e-5, 1e20)}, WriteFormat::ascii, 6);
    const std::string text = test::readText(file);
    CHECK(text.find("    format      ascii;\n    class       vectorField;\n    object      U;\n") !=
          std::string::npos);
    CHECK(text.find("\n2\n(\n(0.1 0.333333 0)\n(-2 1e-05 1e+20)\n)\n") != std::string::npos);
    const auto read = std::get<VectorField>(readFieldFile(file));
    CHECK(read[0].y() == 0.333333);  // six digits were asked for, six come back

    writeFieldFile(file, "type", LabelField{0, 1, 2}, WriteFormat::ascii, 6);
    CHECK(test::readText(file).find("class       labelField;") != std::string::npos);
    CHECK(test::readText(file).find("\n3\n(\n0\n1\n2\n)\n") != std::string::npos);
}

TEST_CASE("binary field files hold raw little-endian values", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-binary");
    const fs::path file = scratch.path() / "p";
    const ScalarField values{1.5, -2.25};
    writeFieldFile(file, "p", values, WriteFormat::binary, 6);
    const std::string text = test::readText(file);
    CHECK(text.find("    format      binary;\n    class       scalarField;\n    object      p;\n"
                    "    arch        \"LSB;label=64;scalar=64\";\n}") != std::string::npos);
    const std::size_t open = text.find("\n2\n(");
    REQUIRE(open != std::string::npos);
    // 1.5 = 0x3FF8000000000000, least significant byte first.
    const std::string expected("\x00\x00\x00\x00\x00\x00\xF8\x3F", 8);
    CHECK(text.substr(open + 4, 8) == expected);
    CHECK(text.substr(open + 4 + 16, 2) == ")\n");
}

TEST_CASE("field files in OpenFOAM's own layout are read", "[FieldFile]")
{
    const fs::path data = fs::path(MPS_TEST_DATA_DIR) / "core" / "fieldFiles";
    CHECK(std::get<ScalarField>(readFieldFile(data / "openfoamScalarField")) == ScalarField{0, 1.5, -2e-05, 3});
    CHECK(std::get<VectorField>(readFieldFile(data / "openfoamVectorField")) ==
          VectorField{Vector(0, 0, 0), Vector(0.1, -0.2, 0.3)});
    // Big-endian 32-bit labels, as another machine's OpenFOAM may write them.
    CHECK(std::get<LabelField>(readFieldFile(data / "labelFieldMSB32")) == LabelField{1, -2, 70000});
    CHECK(isFieldFile(data / "openfoamScalarField"));
    CHECK_FALSE(isFieldFile(data / "notAFieldFile"));
    CHECK_FALSE(isFieldFile(data / "volScalarField"));
    CHECK_FALSE(isFieldFile(data / "missing"));
    CHECK_FALSE(isFieldFile(data));
}

TEST_CASE("truncated field files are rejected with the file and position", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-truncated");
    const fs::path whole = scratch.path() / "whole";
    const fs::path cut = scratch.path() / "cut";
    const VectorField values = awkwardVectors(50);

    for (const WriteFormat format : {WriteFormat::ascii, WriteFormat::binary}) {
        writeFieldFile(whole, "U", values, format, 17);
        const std::string text = test::readText(whole);
        const std::size_t body = text.find("\n50\n(") + 5;  // just after '('
        REQUIRE(body > 5);
        // Every cut inside the header, the count, the values and the closing parenthesis.
        int rejected = 0;
        for (std::size_t length = 0; length + 1 < text.size() - std::strlen(foamFileFooter) - 2; length += 7) {
            test::writeText(cut, text.substr(0, length));
            const std::string message = errorOf(cut);
            INFO("cut at " << length << " of " << text.size() << ": " << message);
            CHECK(message.rfind(cut.string(), 0) == 0);  // starts with the file name
            ++rejected;
        }
        CHECK(rejected > 50);

        // A cut in the data says how many values were expected and how many are there.
        const std::size_t complete = 20;
        std::size_t length = body;
        if (format == WriteFormat::binary) {
            length += complete * 24 + 5;
        } else {
            length += 1;  // past the newline after '('
            for (std::size_t i = 0; i < complete; ++i) {
                length = text.find('\n', length) + 1;
            }
        }
        test::writeText(cut, text.substr(0, length));
        const std::string message = errorOf(cut);
        if (format == WriteFormat::binary) {
            CHECK(message == cut.string() + ": expected 50 values, file ends after 20 (at byte offset " +
                                 std::to_string(length) + ")");
        } else {
            const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(length), '\n')) + 1;
            CHECK(message == cut.string() + ":" + std::to_string(line) + ": expected 50 values, file ends after 20");
        }
    }
}

TEST_CASE("corrupt field files are rejected with a precise message", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-corrupt");
    const fs::path file = scratch.path() / "p";
    const std::string header = foamFileHeader("ascii", "scalarField", "p");
    const int dataLine = static_cast<int>(std::count(header.begin(), header.end(), '\n')) + 1;
    const auto line = [&](int offset) { return file.string() + ":" + std::to_string(dataLine + offset) + ": "; };

    test::writeText(file, header + "3\n(\n1\n2\n)\n");
    CHECK(errorOf(file) == line(4) + "expected 3 values, the list closes after 2");
    test::writeText(file, header + "2\n(\n1\n2\n3\n)\n");
    CHECK(errorOf(file) == line(4) + "expected ')' after 2 values (is the count right?), found '3'");
    test::writeText(file, header + "3\n(\n1\nx2\n3\n)\n");
    CHECK(errorOf(file) == line(3) + "expected a scalar (value 2 of 3), found 'x2'");
    test::writeText(file, header + "many\n(\n1\n)\n");
    CHECK(errorOf(file) == line(0) + "expected the number of values, found 'many'");
    test::writeText(file, header + "1\n1\n)\n");
    CHECK(errorOf(file) == line(1) + "expected '(' after the count 1, found '1'");
    test::writeText(file, header + "1\n(\n1\n)\n)\n");
    CHECK(errorOf(file) == line(4) + "expected the end of the file after the list of 1 values, found ')'");

    const std::string vectorHeader = foamFileHeader("ascii", "vectorField", "U");
    test::writeText(file, vectorHeader + "2\n(\n(1 2 3)\n(1 2)\n)\n");
    CHECK(errorOf(file) == line(3) + "expected a vector component (value 2 of 2), found ')'");
    test::writeText(file, vectorHeader + "2\n(\n(1 2 3)\n(1 2 3 4)\n)\n");
    CHECK(errorOf(file) == line(3) + "expected ')' closing vector 2 of 2, found '4)'");
    test::writeText(file, vectorHeader + "1\n(\n1 2 3\n)\n");
    CHECK(errorOf(file) == line(2) + "expected a vector '(x y z)' (value 1 of 1), found '1'");

    const std::string labelHeader = foamFileHeader("ascii", "labelField", "type");
    test::writeText(file, labelHeader + "2\n(\n1\n2.5\n)\n");
    CHECK(errorOf(file) == line(3) + "expected ')' after 2 values (is the count right?), found '.5'");

    // A wrong count in a binary file: the bytes run out, or the ')' is not where it should be.
    writeFieldFile(file, "p", ScalarField{1, 2, 3}, WriteFormat::binary, 6);
    std::string binary = test::readText(file);
    const std::size_t count = binary.find("\n3\n(") + 1;
    const std::size_t size = binary.size();
    const std::size_t data = count + 3;
    binary[count] = '2';
    test::writeText(file, binary);
    CHECK(errorOf(file) == file.string() + ": expected ')' after 2 binary values (is the count right?), found "
                           "byte 0x00 (at byte offset " + std::to_string(data + 16) + ")");
    binary[count] = '9';  // the footer's bytes are read as values, then ')' is missing
    test::writeText(file, binary);
    CHECK(errorOf(file) == file.string() + ": expected ')' after 9 binary values (is the count right?), found "
                           "'*' (at byte offset " + std::to_string(data + 72) + ")");
    binary.replace(count, 1, "99");
    test::writeText(file, binary);
    CHECK(errorOf(file) == file.string() + ": expected 99 values, file ends after " +
                               std::to_string((size + 1 - (data + 1)) / 8) + " (at byte offset " + std::to_string(size + 1) + ")");
    // A huge count must not make the reader allocate it.
    binary.replace(count, 2, "99999999999999");
    test::writeText(file, binary);
    CHECK_THROWS_WITH(readFieldFile(file), Catch::Contains("expected 99999999999999 values, file ends after"));
}

TEST_CASE("field file headers are checked", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-header");
    const fs::path file = scratch.path() / "p";
    test::writeText(file, "1\n(\n1\n)\n");
    CHECK(errorOf(file) == file.string() + ":1: expected a FoamFile header, found '1'");
    test::writeText(file, "");
    CHECK(errorOf(file) == file.string() + ":1: expected a FoamFile header, found the end of the file");
    test::writeText(file, "/* banner */\nFoamFile\n{\n    format ascii;\n    class scalarField;\n");
    CHECK(errorOf(file) == file.string() + ":6: the FoamFile header is not closed (expected '}'), found the end of the file");

    const std::string header = foamFileHeader("ascii", "volScalarField", "p");
    test::writeText(file, header + "1\n(\n1\n)\n");
    const int classLine = static_cast<int>(std::count(header.begin(), header.begin() + static_cast<long>(header.find("class")), '\n')) + 1;
    CHECK(errorOf(file) == file.string() + ":" + std::to_string(classLine) +
                               ": keyword 'class' in dictionary 'p.FoamFile': class 'volScalarField' is not a particle field "
                               "(expected scalarField, vectorField or labelField)");

    test::writeText(file, foamFileHeader("binary", "scalarField", "p", "arch \"LSB;label=64;scalar=128\";") + "0\n()\n");
    CHECK_THROWS_WITH(readFieldFile(file), Catch::Contains("unsupported arch \"LSB;label=64;scalar=128\" ('scalar=128')"));
    test::writeText(file, foamFileHeader("binary", "scalarField", "p", "arch \"label=64;scalar=64\";") + "0\n()\n");
    CHECK_THROWS_WITH(readFieldFile(file), Catch::Contains("names no byte order"));

    CHECK_THROWS_WITH(readFieldFile(scratch.path() / "missing"),
                      "cannot open field file '" + (scratch.path() / "missing").string() + "'");
}

TEST_CASE("large ascii field files read quickly", "[FieldFile]")
{
    const test::ScratchFolder scratch("fieldfile-large");
    const fs::path file = scratch.path() / "p";
    const ScalarField values = awkwardScalars(200000);
    writeFieldFile(file, "p", values, WriteFormat::ascii, 17);
    const auto start = std::chrono::steady_clock::now();
    const FieldData read = readFieldFile(file);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(sameBits(read, FieldData(values)));
    // About 0.02 s in Release; the bound only catches a parser gone quadratic or stream-based.
    CHECK(seconds < 5.0);
}
