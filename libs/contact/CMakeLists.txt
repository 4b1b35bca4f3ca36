# Header-only: the contact law is composed at compile time from independent parts.
add_library(dem_contact INTERFACE)
add_library(dem::contact ALIAS dem_contact)
target_include_directories(dem_contact INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_contact INTERFACE dem::core dem::simd)
