#pragma once
// Description
//     A whole time folder: every registered particle field as its own file, plus
//     `uniform/time` (a dictionary with the time value, name, step index, deltaT and any
//     state the next step needs, e.g. for restarts). Writing is atomic: the folder is
//     written beside its final place under a hidden temporary name and renamed into place,
//     so an interrupted write never leaves a half folder for a later `latestTime` restart.

#include "core/Case.hpp"
#include "core/FieldFile.hpp"
#include "core/ParticleFields.hpp"

#include <string>

namespace mps {

struct TimeFolderWriteOptions {
    WriteFormat format = WriteFormat::ascii;
    int precision = 6;
};

// Replaces <case>/<timeName> (if present) with the given fields and `uniformTime`
// (written as uniform/time; may be empty).
void writeTimeFolder(const Case& simulationCase, const std::string& timeName,
                     const ParticleFields& fields, const Dictionary& uniformTime,
                     const TimeFolderWriteOptions& options);

// Reads every field file of the folder; all must have the same length, and position, U,
// p and type must be present. Errors name the folder and file.
ParticleFields readTimeFolder(const Case& simulationCase, const std::string& timeName);

// uniform/time of the folder, or an empty dictionary when it has none.
Dictionary readUniformTime(const Case& simulationCase, const std::string& timeName);

} // namespace mps
