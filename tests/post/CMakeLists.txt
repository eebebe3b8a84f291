mps_add_test(post mpsPost mpsNumerics mpsCore)
# The end-to-end tests run the tools.
add_dependencies(test_post mpsProbes mpsFreeSurface)
