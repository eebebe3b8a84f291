#include "vtk/VtuFile.hpp"

#include "vtk/XmlFileWriting.hpp"

#include <vtkSmartPointer.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace mps::vtk {

void writeVtu(vtkUnstructuredGrid& grid, const std::filesystem::path& file, VtkFormat format)
{
    auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
    writer->SetInputData(&grid);
    writer->SetHeaderTypeToUInt64();
    if (format == VtkFormat::ascii) {
        writer->SetDataModeToAscii();
        writer->SetCompressorTypeToNone(); // the writer compresses by default
    } else {
        writer->SetDataModeToAppended();
        writer->EncodeAppendedDataOff(); // raw bytes: a quarter smaller and faster than base64
        writer->SetCompressorTypeToZLib();
    }
    writeXmlFile(*writer, file);
}

} // namespace mps::vtk
