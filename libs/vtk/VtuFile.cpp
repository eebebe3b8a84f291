#include "vtk/VtuFile.hpp"

#include "core/Error.hpp"

#include <vtkSmartPointer.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <string>
#include <system_error>

namespace mps {

std::filesystem::path temporaryPath(const std::filesystem::path& file)
{
    // Appending rather than "." + name: g++ 12 warns falsely (-Wrestrict) on the latter.
    std::string hidden = ".";
    hidden += file.filename().string();
    hidden += ".tmp";
    return file.parent_path() / hidden;
}

void writeVtu(vtkUnstructuredGrid& grid, const std::filesystem::path& file, VtkFormat format)
{
    const auto temporary = temporaryPath(file);
    auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    writer->SetInputData(&grid);
    writer->SetFileName(temporary.c_str());
    writer->SetHeaderTypeToUInt64();
    if (format == VtkFormat::ascii) {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone(); // the writer compresses by default
    } else {
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff(); // raw bytes: a quarter smaller and faster than base64
        writer->SetCompressorTypeToZLib();
    }

    // VTK reports a failed write through its return value and error code, not exceptions.
    if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error("cannot write VTK file " + file.string());
    }
    std::error_code failed;
    std::filesystem::rename(temporary, file, failed);
    if (failed) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error("cannot rename " + temporary.string() + " to " + file.string() + ": " +
                    failed.message());
    }
}

} // namespace mps
