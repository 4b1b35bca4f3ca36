add_library(dem_core src/ParticleArrays.cpp src/ContactArrays.cpp src/SampleMeans.cpp)
add_library(dem::core ALIAS dem_core)
target_include_directories(dem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_core PUBLIC Eigen3::Eigen)
