# Finds the SuiteSparse libraries the pressure solvers use (Debian's libsuitesparse-dev,
# which ships no CMake package of its own before SuiteSparse 7).
# Defines SuiteSparse::UMFPACK, SuiteSparse::KLU and SuiteSparse::CHOLMOD.

find_path(SuiteSparse_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse)

set(_suitesparse_components umfpack klu cholmod btf amd colamd camd ccolamd suitesparseconfig)
foreach(component IN LISTS _suitesparse_components)
    string(TOUPPER ${component} upper)
    find_library(SuiteSparse_${upper}_LIBRARY NAMES ${component})
    list(APPEND _suitesparse_required SuiteSparse_${upper}_LIBRARY)
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparse REQUIRED_VARS SuiteSparse_INCLUDE_DIR ${_suitesparse_required})

function(_suitesparse_target name library)
    if(NOT TARGET SuiteSparse::${name})
        add_library(SuiteSparse::${name} UNKNOWN IMPORTED)
        set_target_properties(SuiteSparse::${name} PROPERTIES
            IMPORTED_LOCATION "${library}"
            INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparse_INCLUDE_DIR}"
            INTERFACE_LINK_LIBRARIES "${ARGN}")
    endif()
endfunction()

if(SuiteSparse_FOUND)
    _suitesparse_target(Config ${SuiteSparse_SUITESPARSECONFIG_LIBRARY})
    _suitesparse_target(AMD ${SuiteSparse_AMD_LIBRARY} SuiteSparse::Config)
    _suitesparse_target(COLAMD ${SuiteSparse_COLAMD_LIBRARY} SuiteSparse::Config)
    _suitesparse_target(BTF ${SuiteSparse_BTF_LIBRARY})
    _suitesparse_target(CHOLMOD ${SuiteSparse_CHOLMOD_LIBRARY}
        ${SuiteSparse_CAMD_LIBRARY} ${SuiteSparse_CCOLAMD_LIBRARY} SuiteSparse::AMD SuiteSparse::COLAMD)
    _suitesparse_target(UMFPACK ${SuiteSparse_UMFPACK_LIBRARY} SuiteSparse::CHOLMOD SuiteSparse::AMD)
    _suitesparse_target(KLU ${SuiteSparse_KLU_LIBRARY} SuiteSparse::BTF SuiteSparse::AMD SuiteSparse::COLAMD)
endif()
mark_as_advanced(SuiteSparse_INCLUDE_DIR)
