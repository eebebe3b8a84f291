# Shapes the generator fills with particles on one shared lattice (boxes, tanks with wall
# layers, polygons, cylinders, STL surfaces), each tagged fluid or wall, and the generator
# that resolves their overlaps. VTK reads the STL files.
mps_add_library(mpsGeometry mpsCore VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry)
