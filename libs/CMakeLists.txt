# One target per library; dependencies run one way (architecture.md):
# core <- contact, neighbour, boundary, integrate <- solver; core <- setup;
# core <- caseio <- vtkio, post; applications <- all.
foreach(lib core contact neighbour boundary integrate setup solver caseio vtkio post)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
