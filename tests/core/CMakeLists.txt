mps_add_test(core mpsCore)
