#pragma once
// A case folder with an empty constant/ under the system's temporary folder, removed when
// the test ends: for the numerics tests whose models read case files.

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mps::test {

struct ScratchCase {
    std::filesystem::path root;
    explicit ScratchCase(const std::string& name)
        : root(std::filesystem::temp_directory_path() /
               ("mps-test-numerics-" + std::to_string(::getpid()) + "-" + name))
    {
        std::filesystem::remove_all(root);
        std::filesystem::create_directories(root / "constant");
    }
    ~ScratchCase() { std::filesystem::remove_all(root); }
    ScratchCase(const ScratchCase&) = delete;
    ScratchCase& operator=(const ScratchCase&) = delete;
    void write(const std::string& path, const std::string& text) const { std::ofstream(root / path) << text; }
};

} // namespace mps::test
