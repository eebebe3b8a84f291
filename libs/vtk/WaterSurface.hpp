#pragma once
// Description
//     The water of a 3D state as a closed triangle mesh, for ParaView (mpsFreeSurface
//     writes it as postProcessing/freeSurface/<time>/surface.vtp), as DualSPHysics'
//     IsoSurface tool gives it:
//     - each fluid particle's volume is spread over a grid of spacing l0/2 by a smooth
//       kernel of radius 2 l0, w(r) = (1 - r^2/R^2)^3, scaled so that a full lattice sums
//       to 1;
//     - VTK's flying edges take the level 1/2 of that volume fraction.
//     Across a flat layer of the lattice the level lies half-way to the next, empty,
//     layer: l0/2 beyond the outer particles' centres, where the water's volume ends.
//     Where the water meets a wall the mesh closes l0/2 off the wall, so the mesh bounds
//     the water body, the free surface and the wetted walls; drops and splashes are
//     closed pieces of their own.

#include "core/Types.hpp"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <span>

namespace mps::vtk {

// The mesh of the water the particles at `fluid` fill (spacing l0); empty without particles.
vtkSmartPointer<vtkPolyData> waterSurface(std::span<const Vector> fluid, scalar l0);

struct WaterSurfaceSize {
    std::size_t triangles = 0;
    scalar area = 0;
    scalar volume = 0;  // enclosed
};

WaterSurfaceSize measure(vtkPolyData* mesh);

// VTK XML PolyData (binary, appended), written under a temporary name and renamed into place.
void writeWaterSurface(vtkPolyData* mesh, const std::filesystem::path& file);

} // namespace mps::vtk
