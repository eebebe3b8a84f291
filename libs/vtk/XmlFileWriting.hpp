#pragma once
// Description
//     A VTK XML file (.vtu, .vtp) replaced atomically: the configured writer writes under a
//     hidden temporary name beside `file`, which is renamed into place (core/AtomicFile.hpp),
//     so ParaView never reads half a file. VTK reports a failed write through its return
//     value and error code, not exceptions: either is an Error naming the file.

#include <vtkXMLWriter.h>

#include <filesystem>

namespace mps::vtk {

void writeXmlFile(vtkXMLWriter& writer, const std::filesystem::path& file);

} // namespace mps::vtk
