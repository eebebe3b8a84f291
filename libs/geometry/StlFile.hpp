#pragma once
// Description
//     A triangulated surface read from an STL file, ascii or binary, by VTK's vtkSTLReader.
//     Facet corners with the same coordinates in the file are one point (that is how the
//     facets of an STL file share corners); a facet with two equal corners is dropped.
//
//     The format is decided before VTK reads: binary when the file has the 84 + 50 N bytes
//     the triangle count N of its 80-byte header makes, else ascii when it starts with
//     `solid`; anything else (a truncated binary file, another format) is an error. So is
//     a file that is missing, or that VTK's reader cannot parse or reads fewer facets of.
//     VTK's own messages are caught, not printed to its output window, and become the
//     error's text. Every error names the file.
//
// Usage
//     const TriangleSurface surface = readStlFile(caseDirectory / "constant/geometry/hull.stl");

#include "geometry/TriangleSurface.hpp"

#include <filesystem>

namespace mps::geometry {

TriangleSurface readStlFile(const std::filesystem::path& file);

} // namespace mps::geometry
