#include "geometry/StlFile.hpp"

#include "core/Error.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace mps::geometry {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t binaryHeaderBytes = 84;  // 80 bytes of text, the facet count
constexpr std::uintmax_t binaryFacetBytes = 50;   // normal, three corners, attribute

// The facet count of a binary STL file (one whose size agrees with its header's count),
// nothing for an ascii file; `start` is the file's first 84 bytes, or all of a shorter one.
std::optional<std::uint32_t> binaryFacetCount(const std::string& what, std::uintmax_t size, const std::string& start)
{
    std::string notBinary = "shorter than the " + std::to_string(binaryHeaderBytes) + " bytes of a binary STL header";
    if (size >= binaryHeaderBytes) {
        const auto byte = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(start[80 + i])); };
        const std::uint32_t count = byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24;  // little endian
        const std::uintmax_t expected = binaryHeaderBytes + binaryFacetBytes * count;
        if (size == expected) {
            return count;
        }
        notBinary = "its header gives " + std::to_string(count) + " facets, which take " + std::to_string(expected) +
                 " bytes, but the file has " + std::to_string(size) + ": is it truncated?";
    }
    if (start.rfind("solid", 0) == 0) {
        return std::nullopt;
    }
    throw Error(what + " is neither a binary STL file (" + notBinary +
                ") nor an ascii one (which starts with 'solid')");
}

// VTK's error messages about one reader, caught so that they reach our error rather than
// VTK's output window; warnings are dropped.
class VtkErrors {
public:
    explicit VtkErrors(vtkSTLReader& reader)
    {
        command_->SetCallback(&VtkErrors::collect);
        command_->SetClientData(this);
        reader.AddObserver(vtkCommand::ErrorEvent, command_);
        reader.AddObserver(vtkCommand::WarningEvent, command_);
        // The pipeline adds that the reader failed: said already.
        reader.GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silence_);
    }

    const std::vector<std::string>& messages() const { return messages_; }

private:
    // VTK's text is "ERROR: In <source>, line <n>\n<class> (<address>): <message>\n\n".
    static void collect(vtkObject*, unsigned long event, void* self, void* text)
    {
        if (event != vtkCommand::ErrorEvent) {
            return;
        }
        std::string message = static_cast<const char*>(text);
        if (const auto start = message.find("): "); start != std::string::npos) {
            message.erase(0, start + 3);
        }
        message.erase(message.find_last_not_of(" \n") + 1);
        static_cast<VtkErrors*>(self)->messages_.push_back(message);
    }

    vtkNew<vtkCallbackCommand> command_;
    vtkNew<vtkCallbackCommand> silence_;
    std::vector<std::string> messages_;
};

} // namespace

TriangleSurface readStlFile(const fs::path& file)
{
    const std::string what = "STL file '" + file.string() + "'";
    std::error_code error;
    if (!fs::is_regular_file(file, error)) {
        throw Error(what + " does not exist or is not a file");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw Error(what + " cannot be opened");
    }
    std::string start(binaryHeaderBytes, '\0');
    in.read(start.data(), static_cast<std::streamsize>(start.size()));
    start.resize(static_cast<std::size_t>(in.gcount()));
    const auto facets = binaryFacetCount(what, fs::file_size(file, error), start);

    vtkNew<vtkSTLReader> reader;
    reader->MergingOff();  // merged below, by exact coordinates
    const VtkErrors errors(*reader);
    reader->SetFileName(file.c_str());
    reader->Update();
    if (!errors.messages().empty()) {
        throw Error(what + " cannot be read: " + errors.messages().front());
    }
    vtkPolyData& read = *reader->GetOutput();
    vtkCellArray& polygons = *read.GetPolys();
    if (facets && static_cast<std::uint64_t>(polygons.GetNumberOfCells()) != *facets) {
        throw Error(what + " is a binary STL file of " + std::to_string(*facets) + " facets, but VTK's reader read " +
                    std::to_string(polygons.GetNumberOfCells()));
    }

    TriangleSurface surface;
    std::map<std::array<double, 3>, std::uint32_t> merged;
    const auto pointIndex = [&](vtkIdType id) {
        std::array<double, 3> x{};
        read.GetPoint(id, x.data());
        if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
            throw Error(what + " has a facet corner whose coordinates are not all finite numbers");
        }
        if (const auto known = merged.find(x); known != merged.end()) {
            return known->second;
        }
        if (surface.points.size() == std::numeric_limits<std::uint32_t>::max()) {
            throw Error(what + " has more distinct facet corners than 32-bit indices can number");
        }
        const auto index = static_cast<std::uint32_t>(surface.points.size());
        merged.emplace(x, index);
        surface.points.emplace_back(x[0], x[1], x[2]);
        return index;
    };
    vtkIdType size = 0;
    const vtkIdType* corners = nullptr;
    for (polygons.InitTraversal(); polygons.GetNextCell(size, corners);) {
        const std::array<std::uint32_t, 3> triangle = {pointIndex(corners[0]), pointIndex(corners[1]),
                                                       pointIndex(corners[2])};
        if (triangle[0] != triangle[1] && triangle[1] != triangle[2] && triangle[2] != triangle[0]) {
            surface.triangles.push_back(triangle);
        }
    }
    return surface;
}

} // namespace mps::geometry
