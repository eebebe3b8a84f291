#include "core/Case.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

namespace mps {

namespace fs = std::filesystem;

namespace {

// The value of a folder name that is a number as a whole ("0.01", "1e-05"), or nothing.
std::optional<scalar> timeValueOf(const std::string& name)
{
    // Hidden and temporary folders (".0.1.writing") are never time folders, whatever follows the dot.
    if (name.empty() || name.front() == '.') {
        return std::nullopt;
    }
    scalar value = 0;
    const char* end = name.data() + name.size();
    const auto [last, error] = std::from_chars(name.data(), end, value);
    if (error != std::errc{} || last != end || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

Dictionary readCaseFile(const fs::path& file, const fs::path& root)
{
    std::error_code error;
    if (!fs::is_regular_file(file, error)) {
        const std::string relative = file.lexically_relative(root).generic_string();
        throw Error("cannot find " + relative + " of the case: '" + file.string() +
                    "' does not exist or is not a file");
    }
    return Dictionary::readFile(file);
}

} // namespace

Case::Case(fs::path root) : root_(std::move(root))
{
    std::error_code error;
    if (!fs::exists(root_, error)) {
        throw Error("case directory '" + root_.string() + "' does not exist");
    }
    if (!fs::is_directory(root_, error)) {
        throw Error("case directory '" + root_.string() + "' is not a directory");
    }
}

std::string Case::name() const
{
    fs::path path = fs::absolute(root_).lexically_normal();
    if (!path.has_filename()) {
        path = path.parent_path();  // "damBreak/" names its folder too
    }
    return path.filename().string();
}

std::vector<TimeDirectory> Case::times() const
{
    std::vector<TimeDirectory> times;
    std::error_code error;
    for (const auto& item : fs::directory_iterator(root_, error)) {
        std::error_code typeError;
        if (!item.is_directory(typeError)) {
            continue;
        }
        std::string name = item.path().filename().string();
        if (const auto value = timeValueOf(name)) {
            times.push_back({*value, std::move(name)});
        }
    }
    if (error) {
        throw Error("cannot list the case directory '" + root_.string() + "': " + error.message());
    }
    // Equal values written differently ("0.1", "0.10") are ordered by name to stay deterministic.
    std::sort(times.begin(), times.end(), [](const TimeDirectory& a, const TimeDirectory& b) {
        return a.value != b.value ? a.value < b.value : a.name < b.name;
    });
    return times;
}

Dictionary Case::readSystem(std::string_view name) const
{
    return readCaseFile(system() / name, root_);
}

Dictionary Case::readConstant(std::string_view name) const
{
    return readCaseFile(constant() / name, root_);
}

} // namespace mps
