#include "core/AtomicFile.hpp"

#include "core/Error.hpp"

#include <fstream>
#include <system_error>

namespace mps {

namespace fs = std::filesystem;

fs::path temporaryPathFor(const fs::path& file)
{
    // Appending rather than "." + name: g++ 12 warns falsely (-Wrestrict) on the latter.
    std::string hidden = ".";
    hidden += file.filename().string();
    hidden += ".tmp";
    return file.parent_path() / hidden;
}

void moveIntoPlace(const fs::path& temporary, const fs::path& file)
{
    std::error_code failed;
    fs::rename(temporary, file, failed);
    if (failed) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error("cannot rename " + temporary.string() + " to " + file.string() + ": " + failed.message());
    }
}

void writeFileAtomically(const fs::path& file, const std::string& text, const std::string& what)
{
    const fs::path temporary = temporaryPathFor(file);
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) {
            std::error_code ignored;
            fs::remove(temporary, ignored);
            throw Error("cannot write " + what + " '" + file.string() + "'");
        }
    }
    moveIntoPlace(temporary, file);
}

} // namespace mps
