# The parallel library and the distributed pressure solve: each test program runs once on
# one process and, in a build with MPI, once more on two (mpirun; every rank runs the same
# tests in the same order, so their collective calls meet). OpenMPI refuses root and more
# processes than cores unless told; the environment tells it, so the same line runs as
# any user on any machine.
mps_add_test(parallel mpsParallel mpsNumerics mpsCore)
if(MPS_MPI)
    add_test(NAME parallelTwoProcesses
             COMMAND ${MPS_MPIEXEC} -np 2 $<TARGET_FILE:test_parallel> --use-colour no)
    set_tests_properties(parallelTwoProcesses PROPERTIES LABELS parallel TIMEOUT 600
        ENVIRONMENT "${MPS_TEST_THREADS};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()
