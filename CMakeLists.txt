cmake_minimum_required(VERSION 3.25)
project(mps VERSION 0.1.0 DESCRIPTION "Moving Particle Semi-implicit suite" LANGUAGES CXX)

# Release by default: optimised, but portable (no -march=native) so binaries run on any x86-64.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
# g++ 12 reports -Wrestrict false positives inside std::string concatenation at -O2
# (GCC bug 105329); they hide real warnings, so that one check is off for g++ 12 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-restrict)
endif()

option(MPS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MPS_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

option(MPS_BUILD_TESTS "Build the Catch2 test suite" ON)
# MPI (mpsSolve -parallel), PETSc (the distributed pressure solve) and hypre (whose
# BoomerAMG is one pressure preconditioner; Debian builds it on MPI). OFF builds the
# one-machine suite without them: -parallel, `solver PETSc` and `preconditioner BoomerAMG`
# are then errors that say so.
option(MPS_MPI "Build with MPI, PETSc and hypre" ON)
option(MPS_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SuiteSparse REQUIRED)
if(MPS_MPI)
    set(MPI_CXX_SKIP_MPICXX TRUE)
    find_package(MPI REQUIRED COMPONENTS CXX)
    find_package(HYPRE REQUIRED)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(PETSc REQUIRED IMPORTED_TARGET PETSc)
    # mpirun for the tests that run on two processes (as root it needs --allow-run-as-root).
    find_program(MPS_MPIEXEC NAMES mpirun mpiexec REQUIRED)
endif()
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOGeometry IOXML)
# g++ 12 implements OpenMP 4.5; nothing here needs more.
find_package(OpenMP)

# The reference data the validation tests read (etc/data/README.md); a folder of your own
# laid out the same way can stand in for it.
set(MPS_DATA_DIR "${PROJECT_SOURCE_DIR}/etc/data" CACHE PATH
    "Experimental reference data (Lobovsky 2014, Martin & Moyce 1952)")

add_subdirectory(libs)
add_subdirectory(applications)

if(MPS_BUILD_TESTS)
    find_package(Catch2 2.13 REQUIRED)
    enable_testing()
    add_subdirectory(tests)
endif()

if(MPS_BUILD_BENCHMARKS)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
        add_subdirectory(benchmarks)
    else()
        message(STATUS "Google Benchmark not found: benchmarks are not built")
    endif()
endif()
