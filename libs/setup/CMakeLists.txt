add_library(dem_setup src/SizeDistribution.cpp src/RandomPlacement.cpp src/RoughBase.cpp src/GeometricCompaction.cpp)
add_library(dem::setup ALIAS dem_setup)
target_include_directories(dem_setup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_setup PUBLIC dem::core dem::neighbour)
