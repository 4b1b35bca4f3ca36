add_library(dem_boundary INTERFACE)
add_library(dem::boundary ALIAS dem_boundary)
target_include_directories(dem_boundary INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_boundary INTERFACE dem::core)
