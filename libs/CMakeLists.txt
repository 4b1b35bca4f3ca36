# One target per library; dependencies run one way (docs/developer/architecture.md):
# core <- contact, neighbour, boundary, integrate <- solver; core <- setup;
# core <- caseio <- vtkio, post; applications <- all.
set(DEM_LIB_FOLDERS core contact neighbour boundary integrate setup solver caseio vtkio post app
    CACHE STRING "The library folders to build (all by default; for partial developer builds)")
foreach(lib ${DEM_LIB_FOLDERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
