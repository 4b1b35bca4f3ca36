add_library(dem_integrate INTERFACE)
add_library(dem::integrate ALIAS dem_integrate)
target_include_directories(dem_integrate INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_integrate INTERFACE dem::core dem::simd)
