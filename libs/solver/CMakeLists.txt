add_library(dem_solver INTERFACE)
add_library(dem::solver ALIAS dem_solver)
target_include_directories(dem_solver INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_solver INTERFACE dem::core dem::contact dem::neighbour dem::pairloop dem::boundary dem::integrate)
