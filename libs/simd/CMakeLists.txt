# Header-only: every vector intrinsic of the project (docs/developer/simd.md): the lanes the
# force laws are written over, the pair loop's scans and gathers, the integrator's passes. The
# templates here know no contact law, list or batch type: their users pass them in.
add_library(dem_simd INTERFACE)
add_library(dem::simd ALIAS dem_simd)
target_include_directories(dem_simd INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_simd INTERFACE dem::core)
