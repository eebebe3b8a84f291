mps_add_application(mpsPost mpsVtk mpsNumerics mpsCore)
