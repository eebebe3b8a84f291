#pragma once
// Description
//     What the fuzz targets and the corpus-replay test demand of the readers, for one input:
//     - the dictionary reader (Dictionary::parse, then typed look-ups of every keyword)
//       either accepts the text or throws an mps::Error positioned at a file and line;
//       what it accepts is written by toString() and read back to the same text;
//     - the field-file reader (readFieldFile) either accepts the bytes or throws an
//       mps::Error whose message names the file; what it accepts is written in ascii
//       (precision 17) and binary and read back to the same values.
//     Anything else (another exception type, an error without a position, a changed
//     round trip) is thrown as a ReaderFinding. Crashes, hangs and sanitizer reports are
//     left to the harness (libFuzzer, or the test runner under MPS_SANITIZE).
//
// Usage
//     try {
//         const auto outcome = fuzz::checkDictionary(text, "system/controlDict");
//     } catch (const fuzz::ReaderFinding& finding) {
//         report(finding.what());
//     }

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mps::fuzz {

// A broken expectation about a reader. Deliberately not an mps::Error, so that no
// reader can produce one by accident.
class ReaderFinding : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

enum class Outcome { accepted, rejected };

// Writes the files the seed dictionaries include into `folder`: `included` (a few entries
// and a sub-dictionary) and `cycle` (which includes itself).
void writeIncludeFiles(const std::filesystem::path& folder);

// Parses `text` as the dictionary file `fileName` (includes resolve relative to it).
Outcome checkDictionary(std::string_view text, const std::string& fileName);

// Writes `bytes` to `scratchFile` (the reader takes only files) and reads it as a field;
// what is accepted is rewritten beside it (`scratchFile` with suffixes) and read back.
Outcome checkFieldFile(std::string_view bytes, const std::filesystem::path& scratchFile);

} // namespace mps::fuzz
