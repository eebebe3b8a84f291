#pragma once
// Description
//     A case directory as OpenFOAM lays it out: system/ (numerics and run control),
//     constant/ (physics and the generated lattice), time folders named by their time,
//     postProcessing/ (samplers' output) and VTK/ (converted output).
//     Tools never call each other; they meet here.

#include "core/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mps {

struct TimeDirectory {
    scalar value = 0;
    std::string name;  // the folder name exactly as on disk
};

class Case {
public:
    // Throws when `root` is not a directory.
    explicit Case(std::filesystem::path root);

    const std::filesystem::path& root() const { return root_; }
    std::string name() const;  // the root folder's own name, e.g. "damBreak"
    std::filesystem::path system() const { return root_ / "system"; }
    std::filesystem::path constant() const { return root_ / "constant"; }
    std::filesystem::path postProcessing() const { return root_ / "postProcessing"; }
    std::filesystem::path timePath(std::string_view timeName) const { return root_ / timeName; }

    // Folders whose whole name is a number, sorted by value (hidden and temporary folders skipped).
    std::vector<TimeDirectory> times() const;

    // system/<name> and constant/<name>; a missing file is an error naming its path.
    Dictionary readSystem(std::string_view name) const;
    Dictionary readConstant(std::string_view name) const;

private:
    std::filesystem::path root_;
};

} // namespace mps
