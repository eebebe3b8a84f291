# The neighbour search benchmark of docs/neighbourSearch.md (Sun et al., figures 2 and 3).
add_executable(benchmarkNeighbourSearch benchmarkNeighbourSearch.cpp)
target_link_libraries(benchmarkNeighbourSearch PRIVATE mpsNumerics)
