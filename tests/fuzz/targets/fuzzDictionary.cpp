// libFuzzer target: the dictionary reader and its typed look-ups (tests/fuzz/ReaderChecks.hpp).
// Includes resolve in a scratch folder holding the seeds' include files.

#include "FindingReport.hpp"
#include "ScratchFolder.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace {

const mps::fuzz::ScratchFolder& scratch()
{
    static const mps::fuzz::ScratchFolder folder("mpsFuzzDictionary");
    return folder;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    mps::fuzz::writeIncludeFiles(scratch().path());
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::string fileName = (scratch().path() / "dictionary").string();
    mps::fuzz::runOrAbort([&] { mps::fuzz::checkDictionary(text, fileName); });
    return 0;
}
