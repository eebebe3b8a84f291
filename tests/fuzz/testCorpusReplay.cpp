// Every seed and every stored crash reproducer under tests/data/fuzz/ goes through both
// readers with the fuzzers' own checks (ReaderChecks.hpp): accepted, or rejected with an
// mps::Error that names the line (dictionaries) or the file (field files). A crash or a
// sanitizer report (MPS_SANITIZE builds) fails the program itself.
//
// Reproducers of hangs (crashes/timeout-*): macros that double what they copy at every
// level. The reader bounds what macros may copy in one read, so they are rejected at once.

#include "ReaderChecks.hpp"
#include "ScratchFolder.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

using namespace mps;
namespace fs = std::filesystem;

namespace {

const fs::path dataDir = fs::path(MPS_TEST_DATA_DIR) / "fuzz";

std::string readBytes(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

bool isHang(const fs::path& file)
{
    return file.filename().string().starts_with("timeout-");
}

enum class Inputs { quick, hangs };

// The corpus and crash files of a target, in a stable order.
std::vector<fs::path> inputsOf(const std::string& target, Inputs which = Inputs::quick)
{
    std::vector<fs::path> files;
    for (const char* folder : {"corpus", "crashes"}) {
        const fs::path dir = dataDir / target / folder;
        if (fs::is_directory(dir)) {
            for (const auto& item : fs::directory_iterator(dir)) {
                if (item.is_regular_file() && item.path().filename() != ".gitkeep" &&
                    isHang(item.path()) == (which == Inputs::hangs)) {
                    files.push_back(item.path());
                }
            }
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

bool startsWith(const fs::path& file, std::string_view prefix)
{
    return file.filename().string().starts_with(prefix);
}

// Replays one input through the dictionary checks; a finding fails the test case.
fuzz::Outcome replayDictionary(const fs::path& input, const std::string& fileName)
{
    INFO("input: " << input.string());
    try {
        return fuzz::checkDictionary(readBytes(input), fileName);
    } catch (const fuzz::ReaderFinding& finding) {
        FAIL_CHECK(finding.what());
    }
    return fuzz::Outcome::rejected;
}

} // namespace

TEST_CASE("Every dictionary seed and reproducer is read or rejected with a line", "[fuzz][dictionary]")
{
    const fuzz::ScratchFolder scratch("mpsReplayDictionary");
    fuzz::writeIncludeFiles(scratch.path());
    const std::string fileName = (scratch.path() / "dictionary").string();

    const auto inputs = inputsOf("dictionary");
    REQUIRE(inputs.size() >= 40);
    int accepted = 0;
    for (const fs::path& input : inputs) {
        INFO("input: " << input.string());
        const fuzz::Outcome outcome = replayDictionary(input, fileName);
        accepted += outcome == fuzz::Outcome::accepted;
        // The tutorials' and the hand-written seeds are valid input by construction.
        if (startsWith(input, "damBreak.") || startsWith(input, "handwritten.macros")) {
            CHECK(outcome == fuzz::Outcome::accepted);
        }
    }
    CHECK(accepted >= 30);
}

TEST_CASE("Dictionaries that made the reader hang are rejected in time", "[hang][fuzz][dictionary]")
{
    const fuzz::ScratchFolder scratch("mpsReplayDictionaryHangs");
    const std::string fileName = (scratch.path() / "dictionary").string();
    const auto inputs = inputsOf("dictionary", Inputs::hangs);
    REQUIRE(inputs.size() == 2);
    for (const fs::path& input : inputs) {
        INFO("input: " << input.string());
        CHECK(replayDictionary(input, fileName) == fuzz::Outcome::rejected);
    }
}

TEST_CASE("Every field-file seed and reproducer is read or rejected naming the file", "[fuzz][fieldFile]")
{
    const fuzz::ScratchFolder scratch("mpsReplayFieldFile");
    const fs::path scratchFile = scratch.path() / "field";

    const auto inputs = inputsOf("fieldFile");
    REQUIRE(inputs.size() >= 10);
    for (const fs::path& input : inputs) {
        INFO("input: " << input.string());
        fuzz::Outcome outcome = fuzz::Outcome::rejected;
        try {
            outcome = fuzz::checkFieldFile(readBytes(input), scratchFile);
        } catch (const fuzz::ReaderFinding& finding) {
            FAIL_CHECK(finding.what());
        }
        // Files the suite wrote must read; the one that is not a field file must not.
        if (startsWith(input, "suite.") || startsWith(input, "damBreak.")) {
            CHECK(outcome == fuzz::Outcome::accepted);
        }
        if (input.filename() == "core.notAFieldFile") {
            CHECK(outcome == fuzz::Outcome::rejected);
        }
    }
}
