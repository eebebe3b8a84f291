mps_add_test(geometry mpsGeometry mpsCore)
# The tool tests run the built mpsGenerate.
add_dependencies(test_geometry mpsGenerate)
