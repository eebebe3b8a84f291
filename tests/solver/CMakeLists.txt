mps_add_test(solver mpsNumerics mpsCore)
add_dependencies(test_solver mpsSolve)
