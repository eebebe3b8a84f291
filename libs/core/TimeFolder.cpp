#include "core/TimeFolder.hpp"

#include <algorithm>
#include <array>
#include <filesystem>
#include <system_error>

namespace mps {

namespace fs = std::filesystem;

namespace {

constexpr std::array<const char*, 4> requiredFields{"position", "U", "p", "type"};

// Field names become file names inside the time folder, beside uniform/.
void checkFieldName(const std::string& name, const fs::path& folder)
{
    if (name.empty() || name.front() == '.' || name.find('/') != std::string::npos ||
        name == "uniform") {
        throw Error("cannot write particle field '" + name + "' into time folder '" + folder.string() +
                    "': a field name must be a plain file name, not hidden and not 'uniform'");
    }
}

std::string reason(const std::error_code& error)
{
    return error.message();
}

// Removes what a failed write left behind; a second failure here must not hide the first.
void removeQuietly(const fs::path& path)
{
    std::error_code ignored;
    fs::remove_all(path, ignored);
}

fs::path timeFolderOf(const Case& simulationCase, const std::string& timeName)
{
    const fs::path folder = simulationCase.timePath(timeName);
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        throw Error("time folder '" + folder.string() + "' does not exist");
    }
    return folder;
}

} // namespace

void writeTimeFolder(const Case& simulationCase, const std::string& timeName,
                     const ParticleFields& fields, const Dictionary& uniformTime,
                     const TimeFolderWriteOptions& options)
{
    const fs::path target = simulationCase.timePath(timeName);
    if (timeName.empty() || timeName.front() == '.' || timeName.find('/') != std::string::npos) {
        throw Error("'" + timeName + "' is not a valid time folder name");
    }
    for (const std::string& name : fields.names()) {
        checkFieldName(name, target);
    }

    // Hidden names, so Case::times() and a latestTime restart never see a half-written folder.
    const fs::path temporary = simulationCase.root() / ("." + timeName + ".writing");
    const fs::path previous = simulationCase.root() / ("." + timeName + ".old");

    std::error_code error;
    fs::remove_all(temporary, error);  // a leftover of an interrupted run
    if (!fs::create_directory(temporary, error) || error) {
        throw Error("cannot write time folder '" + target.string() + "': cannot create '" +
                    temporary.string() + "': " + reason(error));
    }
    try {
        for (const std::string& name : fields.names()) {
            writeFieldFile(temporary / name, name, fields.data(name), options.format, options.precision);
        }
        if (!uniformTime.empty()) {
            const fs::path uniform = temporary / "uniform";
            fs::create_directory(uniform, error);
            if (error) {
                throw Error("cannot create '" + uniform.string() + "': " + reason(error));
            }
            uniformTime.writeFile(uniform / "time", "dictionary", "time");
        }
    } catch (const Error& failure) {
        removeQuietly(temporary);
        throw Error("cannot write time folder '" + target.string() + "': " + failure.what());
    } catch (...) {
        removeQuietly(temporary);
        throw;
    }

    // Replace in two renames; between them only the hidden old copy exists, which a
    // later write of the same time removes.
    const bool replacing = fs::exists(target, error);
    if (replacing) {
        fs::remove_all(previous, error);
        fs::rename(target, previous, error);
        if (error) {
            removeQuietly(temporary);
            throw Error("cannot replace time folder '" + target.string() + "': cannot move it to '" +
                        previous.string() + "': " + reason(error));
        }
    }
    fs::rename(temporary, target, error);
    if (error) {
        const std::string failure = reason(error);
        if (replacing) {
            std::error_code restoreError;
            fs::rename(previous, target, restoreError);
        }
        removeQuietly(temporary);
        throw Error("cannot move the written time folder '" + temporary.string() + "' to '" +
                    target.string() + "': " + failure);
    }
    if (replacing) {
        removeQuietly(previous);
    }
}

ParticleFields readTimeFolder(const Case& simulationCase, const std::string& timeName)
{
    const fs::path folder = timeFolderOf(simulationCase, timeName);

    // Sorted by name so the registry order, and thus every output, does not depend on the
    // file system's listing order.
    std::vector<fs::path> files;
    std::error_code error;
    for (const auto& item : fs::directory_iterator(folder, error)) {
        std::error_code typeError;
        if (item.is_regular_file(typeError) && isFieldFile(item.path())) {
            files.push_back(item.path());
        }
    }
    if (error) {
        throw Error("cannot list time folder '" + folder.string() + "': " + reason(error));
    }
    std::sort(files.begin(), files.end());

    std::vector<std::pair<std::string, FieldData>> read;
    for (const fs::path& file : files) {
        FieldData data = readFieldFile(file);
        if (!read.empty() && sizeOf(data) != sizeOf(read.front().second)) {
            throw Error("time folder '" + folder.string() + "': field file '" +
                        file.filename().string() + "' has " + std::to_string(sizeOf(data)) +
                        " values but '" + read.front().first + "' has " +
                        std::to_string(sizeOf(read.front().second)));
        }
        read.emplace_back(file.filename().string(), std::move(data));
    }
    for (const char* name : requiredFields) {
        const bool present = std::any_of(read.begin(), read.end(),
                                         [&](const auto& field) { return field.first == name; });
        if (!present) {
            throw Error("time folder '" + folder.string() + "' has no field file '" + name +
                        "' (every time folder needs position, U, p and type)");
        }
    }

    ParticleFields fields(sizeOf(read.front().second));
    for (auto& [name, data] : read) {
        try {
            fields.insert(name, std::move(data));
        } catch (const Error& failure) {
            throw Error("time folder '" + folder.string() + "', field file '" + name + "': " +
                        failure.what());
        }
    }
    return fields;
}

Dictionary readUniformTime(const Case& simulationCase, const std::string& timeName)
{
    const fs::path file = timeFolderOf(simulationCase, timeName) / "uniform" / "time";
    std::error_code error;
    if (!fs::exists(file, error)) {
        return Dictionary("time");
    }
    return Dictionary::readFile(file);
}

} // namespace mps
