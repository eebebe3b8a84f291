mps_add_test(vtk mpsVtk mpsCore)
# The tests run the real tool.
add_dependencies(test_vtk mpsToVTK)
