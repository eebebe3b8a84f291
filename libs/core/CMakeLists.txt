# Dictionaries, the case and its time folders, particle fields and their files,
# and the command-line conventions every tool shares.
mps_add_library(mpsCore Eigen3::Eigen Boost::program_options)
target_compile_definitions(mpsCore PRIVATE MPS_VERSION="${PROJECT_VERSION}"
                                          MPS_ETC_DIR="${PROJECT_SOURCE_DIR}/etc")
