#pragma once
// Description
//     The two files that make ParaView open a folder of VTK XML files (.vtu by default;
//     .vtp for mpsFreeSurface's outlines and water surfaces) as one animated data set, both
//     listing (file, physical time) pairs sorted by time, files relative to the index's own
//     folder:
//       <name>.vtu.series  ParaView's JSON file series (<name>.vtp.series for .vtp files)
//                          {"file-series-version": "1.0", "files": [{"name": ..., "time": ...}]}
//       <name>.pvd         a VTKFile of type Collection with one DataSet (timestep, file) each
//     Times are written as the shortest decimal that reads back to the same double, so
//     they equal the time folders' values exactly. Both files are written under a hidden
//     temporary name and renamed into place.
//
//     Re-running a conversion must keep what earlier runs listed: read() loads an existing
//     index (the .series, or the .pvd when there is no .series), insert() adds or replaces
//     entries, removeMissing() drops entries whose file is gone.
//
// Usage
//     auto index = mps::vtk::TimeSeriesIndex::read(caseRoot / "VTK", "damBreak");
//     index.insert("damBreak_100.vtu", 0.1);
//     index.removeMissing();
//     index.write();

#include "core/Types.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace mps::vtk {

struct TimeSeriesEntry {
    std::string file; // relative to the index's folder
    scalar time = 0;
};

class TimeSeriesIndex {
public:
    // An empty index for <folder>/<name>.<extension>.series and <folder>/<name>.pvd, the
    // extension that of the files it lists.
    TimeSeriesIndex(std::filesystem::path folder, std::string name, std::string extension = "vtu");

    // The index as on disk; a file that exists but cannot be parsed is an Error naming it
    // (rather than silently forgetting what it listed).
    static TimeSeriesIndex read(std::filesystem::path folder, std::string name, std::string extension = "vtu");

    std::filesystem::path seriesFile() const { return folder_ / (name_ + "." + extension_ + ".series"); }
    std::filesystem::path pvdFile() const { return folder_ / (name_ + ".pvd"); }

    // Adds an entry, replacing any with the same file or the same time (ParaView shows one
    // data set per time), and keeps the entries sorted by time.
    void insert(const std::string& file, scalar time);
    // Drops the entries whose file no longer exists in the folder.
    void removeMissing();

    const std::vector<TimeSeriesEntry>& entries() const { return entries_; }

    // Writes both files (creating the folder if needed).
    void write() const;

private:
    void readSeries();
    void readPvd();

    std::filesystem::path folder_;
    std::string name_;
    std::string extension_;
    std::vector<TimeSeriesEntry> entries_;
};

// The shortest text that reads back to exactly `value` ("0.1", "1e-05", "0").
std::string roundTripNumber(scalar value);

} // namespace mps::vtk
