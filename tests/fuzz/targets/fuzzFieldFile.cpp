// libFuzzer target: the field-file reader, ascii and binary (tests/fuzz/ReaderChecks.hpp).
// The reader takes only a path, so every input is written to a scratch file first.

#include "FindingReport.hpp"
#include "ScratchFolder.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const mps::fuzz::ScratchFolder scratch("mpsFuzzFieldFile");
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    mps::fuzz::runOrAbort([&] { mps::fuzz::checkFieldFile(bytes, scratch.path() / "field"); });
    return 0;
}
