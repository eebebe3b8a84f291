# Reduced versions of tutorials/stability's cases, run through runCase with the built tools.
mps_add_test(stability mpsCore)
add_dependencies(test_stability mpsGenerate mpsSolve)
target_compile_definitions(test_stability PRIVATE MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The report's figures (tutorials/stability/stability.py), on synthetic runs: any python3.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME stabilityReport
    COMMAND ${Python3_EXECUTABLE} -B -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "test_*.py" -v)
set_tests_properties(stabilityReport PROPERTIES LABELS stability
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tutorials/stability")
