# Applications grouped as OpenFOAM groups them; each folder holds one tool whose
# folder name is the executable's name.
function(mps_add_application folder)
    get_filename_component(name ${folder} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
    add_executable(${name} ${sources})
    target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()

foreach(application
        preProcessing/mpsGenerate
        solvers/mpsSolve
        postProcessing/mpsProbes
        postProcessing/mpsFreeSurface
        dataConversion/mpsToVTK)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${application}/CMakeLists.txt)
        add_subdirectory(${application})
    endif()
endforeach()
