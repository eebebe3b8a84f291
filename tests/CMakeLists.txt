# Catch2 test programs, one per library or tool: tests/<folder>/*.cpp -> test_<folder>,
# declared in tests/<folder>/CMakeLists.txt as mps_add_test(<folder> <libraries>).
set(MPS_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
# ctest -j 2 runs two tests at once on the two cores CI has: one OpenMP thread each, not the
# tools' default of every core each (tests/tutorials/test_threads.py checks that default).
set(MPS_TEST_THREADS OMP_NUM_THREADS=1)
add_library(mpsTestMain OBJECT main.cpp)
target_link_libraries(mpsTestMain PUBLIC Catch2::Catch2)

function(mps_add_test folder)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    set(name test_${folder})
    add_executable(${name} ${sources} $<TARGET_OBJECTS:mpsTestMain>)
    target_link_libraries(${name} PRIVATE Catch2::Catch2 ${ARGN})
    target_compile_definitions(${name} PRIVATE
        MPS_TEST_DATA_DIR="${MPS_TEST_DATA_DIR}"
        MPS_BINARY_DIR="${PROJECT_BINARY_DIR}/bin"
        MPS_ETC_DIR="${PROJECT_SOURCE_DIR}/etc")
    add_test(NAME ${folder} COMMAND ${name} --use-colour no)
    set_tests_properties(${folder} PROPERTIES LABELS ${folder} ENVIRONMENT ${MPS_TEST_THREADS})
endfunction()

foreach(folder core geometry parallel numerics neighbours solver post vtk validation tutorials fuzz stability)
    add_subdirectory(${folder})
endforeach()
