# Robustness of the dictionary and field-file readers to bad input (docs/robustness.md).
#
# Two ways in:
# - Included from tests/CMakeLists.txt (the normal build, any compiler): test_fuzz, a
#   Catch2 program replaying every seed and crash file under tests/data/fuzz/.
# - Configured on its own with clang (etc/fuzz does this):
#       cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
#   the libFuzzer targets fuzzDictionary and fuzzFieldFile. This standalone project
#   compiles libs/core's sources itself, instrumented for coverage and sanitizers, so the
#   fuzzers need no change to the suite's build and never mix instrumented and plain code.
cmake_minimum_required(VERSION 3.25)

if(COMMAND mps_add_test)
    mps_add_test(fuzz mpsCore)
    return()
endif()

project(mpsFuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "The fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
add_compile_options(-Wall -Wextra -Wpedantic -fno-omit-frame-pointer)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

set(mps_root ${CMAKE_CURRENT_SOURCE_DIR}/../..)
# Undefined behaviour stops the run (no recovery), so libFuzzer records it as a crash.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)

# All of libs/core, as mpsCore is built: the readers pull in the writer, and the writer
# the application helpers (version for the banner).
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${mps_root}/libs/core/*.cpp)
add_library(mpsCoreFuzz STATIC ${core_sources} ReaderChecks.cpp)
target_include_directories(mpsCoreFuzz PUBLIC ${mps_root}/libs ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpsCoreFuzz PUBLIC Eigen3::Eigen Boost::program_options)
target_compile_options(mpsCoreFuzz PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_options(mpsCoreFuzz PUBLIC ${sanitizers})
# The suite's version, as libs/core/CMakeLists.txt passes it (for the banner).
file(READ ${mps_root}/CMakeLists.txt mps_top_level)
string(REGEX MATCH "project\\(mps VERSION ([0-9.]+)" mps_project "${mps_top_level}")
target_compile_definitions(mpsCoreFuzz PRIVATE MPS_VERSION="${CMAKE_MATCH_1}"
                                                 MPS_ETC_DIR="${mps_root}/etc")

foreach(target fuzzDictionary fuzzFieldFile)
    add_executable(${target} targets/${target}.cpp)
    target_link_libraries(${target} PRIVATE mpsCoreFuzz)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The suite's writer producing the field-file seeds (etc/fuzz runs it).
add_executable(fuzzSeedFields seeds/writeSeedFields.cpp)
target_link_libraries(fuzzSeedFields PRIVATE mpsCoreFuzz)

# The corpus-replay test, here under the same sanitizers as the fuzzers (run it directly:
# build-fuzz/fuzzReplay).
find_package(Catch2 2.13 REQUIRED)
add_executable(fuzzReplay testCorpusReplay.cpp ${mps_root}/tests/main.cpp)
target_link_libraries(fuzzReplay PRIVATE mpsCoreFuzz Catch2::Catch2)
target_compile_definitions(fuzzReplay PRIVATE MPS_TEST_DATA_DIR="${mps_root}/tests/data")
