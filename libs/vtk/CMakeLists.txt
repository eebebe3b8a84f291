# Particle fields as VTK XML files (.vtu) and the time-series indexes ParaView opens
# (.vtu.series, .pvd), and the water's surface as a mesh (vtkFlyingEdges3D). VTK's own XML
# writers and readers do the file formats.
mps_add_library(mpsVtk mpsCore VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOXML)
