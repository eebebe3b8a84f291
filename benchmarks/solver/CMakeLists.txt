# The paper's dam break (7200 fluid particles, l0 = 0.005 m, Lobovsky geometry) for a fixed
# physical time: wall time, steps, microseconds per particle-step and the per-stage split.
add_executable(benchmarkDamBreak benchmarkDamBreak.cpp)
target_include_directories(benchmarkDamBreak PRIVATE ${PROJECT_SOURCE_DIR}/tests/solver)
target_link_libraries(benchmarkDamBreak PRIVATE mpsNumerics mpsCore)
# The shared test case builder also knows where the built tools are.
target_compile_definitions(benchmarkDamBreak PRIVATE MPS_BINARY_DIR="${PROJECT_BINARY_DIR}/bin")
