# Finds hypre (Debian's libhypre-dev), whose BoomerAMG preconditions the pressure solve.
# Debian builds hypre on MPI, so the target carries MPI with it (its C interface, called
# from C++: the deprecated C++ bindings are skipped).
# Defines HYPRE::HYPRE.

find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
find_library(HYPRE_LIBRARY NAMES HYPRE)
set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI COMPONENTS CXX)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HYPRE REQUIRED_VARS HYPRE_INCLUDE_DIR HYPRE_LIBRARY MPI_CXX_FOUND)

if(HYPRE_FOUND AND NOT TARGET HYPRE::HYPRE)
    add_library(HYPRE::HYPRE UNKNOWN IMPORTED)
    set_target_properties(HYPRE::HYPRE PROPERTIES
        IMPORTED_LOCATION "${HYPRE_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES MPI::MPI_CXX)
endif()
mark_as_advanced(HYPRE_INCLUDE_DIR HYPRE_LIBRARY)
