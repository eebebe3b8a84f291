# Each tutorial runs to completion on a copy with a shorter end time and a coarser l0 and
# shows its key physics (python unittest over tutorials/validation, like tests/validation).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME tutorials
    COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "test_*.py" -v)
set_tests_properties(tutorials PROPERTIES LABELS tutorials
    ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tutorials/validation;MPS_DATA_DIR=${MPS_DATA_DIR};MPS_BINARY_DIR=${PROJECT_BINARY_DIR}/bin;MPS_HAVE_MPI=$<BOOL:${MPS_MPI}>;${MPS_TEST_THREADS}")
