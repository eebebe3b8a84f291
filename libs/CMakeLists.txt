# One library per concern (see docs/architecture.md). Each library compiles every .cpp
# in its folder and sub-folders; headers are included as "<library>/<Name>.hpp" from libs/.
function(mps_add_library name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "EXCLUDE")
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    foreach(excluded IN LISTS arg_EXCLUDE)
        list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${excluded})
    endforeach()
    add_library(${name} STATIC ${sources})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/libs)
    target_link_libraries(${name} PUBLIC ${arg_UNPARSED_ARGUMENTS})
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(parallel)
add_subdirectory(numerics)
add_subdirectory(post)
add_subdirectory(vtk)
