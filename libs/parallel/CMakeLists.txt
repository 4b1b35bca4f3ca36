# dem::parallel: wetFlowSolver -parallel over MPI (Debian's Open MPI). The only target that links
# MPI; built where CMake finds it (find_package(MPI) in the top-level CMakeLists.txt).
if(NOT MPI_CXX_FOUND)
  return()
endif()
add_library(dem_parallel src/MpiParallel.cpp)
add_library(dem::parallel ALIAS dem_parallel)
target_include_directories(dem_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_parallel PUBLIC dem::application PRIVATE MPI::MPI_CXX)
