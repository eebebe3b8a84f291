#pragma once
// Description
//     A folder of this process's own under the system's temporary folder, removed at
//     exit, for the files the readers need around an input (include files, the field file).

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace mps::fuzz {

class ScratchFolder {
public:
    explicit ScratchFolder(const std::string& name)
        : path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid())))
    {
        std::filesystem::create_directories(path_);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    ~ScratchFolder()
    {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

} // namespace mps::fuzz
