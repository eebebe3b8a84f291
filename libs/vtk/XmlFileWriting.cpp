#include "vtk/XmlFileWriting.hpp"

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"

#include <system_error>

namespace mps::vtk {

void writeXmlFile(vtkXMLWriter& writer, const std::filesystem::path& file)
{
    const auto temporary = temporaryPathFor(file);
    writer.SetFileName(temporary.c_str());
    if (writer.Write() != 1 || writer.GetErrorCode() != 0) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw Error("cannot write VTK file " + file.string());
    }
    moveIntoPlace(temporary, file);
}

} // namespace mps::vtk
