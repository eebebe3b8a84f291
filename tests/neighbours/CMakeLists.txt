mps_add_test(neighbours mpsNumerics)
