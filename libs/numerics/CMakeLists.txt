# The numerics: kernel and lattice constants, neighbour search, operators, the pressure
# Poisson equation and its solvers, free-surface detection, models and the time loop.
set(openmp "")
if(TARGET OpenMP::OpenMP_CXX)
    set(openmp OpenMP::OpenMP_CXX)
endif()
mps_add_library(mpsNumerics mpsCore SuiteSparse::UMFPACK SuiteSparse::KLU SuiteSparse::CHOLMOD HYPRE::HYPRE ${openmp})
