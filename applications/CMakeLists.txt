# Applications grouped as OpenFOAM groups them; each folder holds one tool, named after
# the folder, declared in its CMakeLists.txt as mps_add_application(<libraries>).
function(mps_add_application)
    get_filename_component(name ${CMAKE_CURRENT_SOURCE_DIR} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

add_subdirectory(preProcessing/mpsGenerate)
add_subdirectory(solvers/mpsSolve)
add_subdirectory(postProcessing/mpsProbes)
add_subdirectory(postProcessing/mpsFreeSurface)
add_subdirectory(dataConversion/mpsToVTK)
