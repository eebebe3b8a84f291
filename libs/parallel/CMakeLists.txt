# Running one case on several processes: the communicator (MPI, or this process alone in a
# build without MPI), the subdomains of system/decomposeParDict, and the particles each
# process owns with the halo copies of its neighbours'.
if(MPS_MPI)
    mps_add_library(mpsParallel mpsCore MPI::MPI_CXX EXCLUDE SerialCommunicator.cpp)
    target_compile_definitions(mpsParallel PUBLIC MPS_HAVE_MPI)
else()
    mps_add_library(mpsParallel mpsCore EXCLUDE MpiCommunicator.cpp)
endif()
