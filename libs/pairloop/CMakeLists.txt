# Header-only: the pair loop (docs/developer/architecture.md), instantiated once per contact law.
add_library(dem_pairloop INTERFACE)
add_library(dem::pairloop ALIAS dem_pairloop)
target_include_directories(dem_pairloop INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_pairloop INTERFACE dem::core dem::simd dem::contact dem::neighbour)
# Threads in the pair loop; without OpenMP the loop runs on one thread.
if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(dem_pairloop INTERFACE OpenMP::OpenMP_CXX)
endif()
