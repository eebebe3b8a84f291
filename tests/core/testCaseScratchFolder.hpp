#pragma once
// A fresh empty folder under the system's temporary directory for one test, removed
// afterwards, so tests that build cases on disk never see each other's files.

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mps::test {

class ScratchFolder {
public:
    explicit ScratchFolder(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("mps-test-" + std::to_string(::getpid()) + "-" + name))
    {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchFolder()
    {
        std::error_code ignored;
        std::filesystem::permissions(path_, std::filesystem::perms::owner_all,
                                     std::filesystem::perm_options::add, ignored);
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline void writeText(const std::filesystem::path& file, const std::string& text)
{
    std::filesystem::create_directories(file.parent_path());
    // A new file rather than a truncated one: ext4 flushes truncated-and-rewritten files to
    // disk on close, which makes tests that rewrite one file hundreds of times slow.
    std::filesystem::remove(file);
    std::ofstream out(file, std::ios::binary);
    out << text;
}

inline std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace mps::test
