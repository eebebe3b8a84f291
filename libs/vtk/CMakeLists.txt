# Particle fields as VTK XML files (.vtu) and the time-series indexes ParaView opens
# (.vtu.series, .pvd). VTK's own XML writers and readers do the file format.
mps_add_library(mpsVtk mpsCore VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
