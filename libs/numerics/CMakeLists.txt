# The numerics: kernel and lattice constants, neighbour search, operators, the pressure
# Poisson equation and its solvers, free-surface detection, models and the time loop.
set(openmp "")
if(TARGET OpenMP::OpenMP_CXX)
    set(openmp OpenMP::OpenMP_CXX)
endif()
if(MPS_MPI)
    mps_add_library(mpsNumerics mpsCore mpsParallel SuiteSparse::UMFPACK SuiteSparse::KLU SuiteSparse::CHOLMOD
                    HYPRE::HYPRE PkgConfig::PETSc ${openmp})
    target_compile_definitions(mpsNumerics PUBLIC MPS_HAVE_HYPRE MPS_HAVE_PETSC)
else()
    mps_add_library(mpsNumerics mpsCore mpsParallel SuiteSparse::UMFPACK SuiteSparse::KLU SuiteSparse::CHOLMOD
                    ${openmp} EXCLUDE pressure/BoomerAMG.cpp pressure/PetscSolver.cpp)
endif()
