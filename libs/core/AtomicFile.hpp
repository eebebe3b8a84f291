#pragma once
// Description
//     Files replaced atomically: written beside the target under a hidden temporary name
//     and renamed over it, so a reader (a restart, ParaView) never sees half a file.
//
// Usage
//     writeFileAtomically(file, text, "dictionary file");
//     // or, for a writer that needs a file name of its own (VTK):
//     const auto temporary = temporaryPathFor(file);
//     ... write temporary ...
//     moveIntoPlace(temporary, file);

#include <filesystem>
#include <string>

namespace mps {

// "<folder>/.<name>.tmp": hidden, and in the target's folder so the rename stays atomic.
std::filesystem::path temporaryPathFor(const std::filesystem::path& file);

// Renames `temporary` over `file`; on failure removes `temporary` and throws an Error
// naming both files.
void moveIntoPlace(const std::filesystem::path& temporary, const std::filesystem::path& file);

// Writes `text` through a temporary file; `what` names the file in errors
// ("cannot write dictionary file '...'").
void writeFileAtomically(const std::filesystem::path& file, const std::string& text, const std::string& what);

} // namespace mps
