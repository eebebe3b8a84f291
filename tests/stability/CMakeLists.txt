# Reduced versions of tutorials/stability's cases, run through runCase with the built tools.
mps_add_test(stability mpsCore)
add_dependencies(test_stability mpsGenerate mpsSolve)
target_compile_definitions(test_stability PRIVATE MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
