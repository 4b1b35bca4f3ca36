add_library(dem_neighbour src/CellList.cpp src/VerletList.cpp)
add_library(dem::neighbour ALIAS dem_neighbour)
target_include_directories(dem_neighbour PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_neighbour PUBLIC dem::core dem::simd dem::contact)
# Threads in the pair loop (PairLoop.hpp); without OpenMP the loop runs on one thread.
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(dem_neighbour PUBLIC OpenMP::OpenMP_CXX)
endif()
