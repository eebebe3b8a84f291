# The paper's dam break (7200 fluid particles, l0 = 0.005 m, Lobovsky geometry) for a fixed
# physical time: wall time, steps, microseconds per particle-step and the per-stage split.
add_executable(benchmarkDamBreak benchmarkDamBreak.cpp)
target_include_directories(benchmarkDamBreak PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(benchmarkDamBreak PRIVATE mpsNumerics mpsCore)
# The shared test case builder also knows where the built tools are.
target_compile_definitions(benchmarkDamBreak PRIVATE MPS_BINARY_DIR="${PROJECT_BINARY_DIR}/bin")

# The cost of a step against the particle count (10^4 to 10^6 fluid particles), with
# pressure iterations and bytes per particle.
add_executable(benchmarkScaling benchmarkScaling.cpp)
target_include_directories(benchmarkScaling PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(benchmarkScaling PRIVATE mpsNumerics mpsCore)
target_compile_definitions(benchmarkScaling PRIVATE MPS_BINARY_DIR="${PROJECT_BINARY_DIR}/bin")
