# Shapes the generator fills with particles on one shared lattice (boxes, tanks with wall
# layers, polygons), each tagged fluid or wall, and the generator that resolves their overlaps.
mps_add_library(mpsGeometry mpsCore)
