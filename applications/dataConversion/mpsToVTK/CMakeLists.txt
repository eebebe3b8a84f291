mps_add_application(mpsVtk mpsCore)
