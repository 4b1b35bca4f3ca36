# dem::vtkio: the only target that links VTK (docs/developer/architecture.md). Its public headers include no
# VTK header, and VTK is linked PRIVATE, so nothing that uses dem::vtkio sees VTK.
add_library(dem_vtkio
  src/Collection.cpp
  src/ContactFile.cpp
  src/NumericArrays.cpp
  src/ParticleFile.cpp
  src/PolyDataFile.cpp
  src/Pieces.cpp)
add_library(dem::vtkio ALIAS dem_vtkio)
target_include_directories(dem_vtkio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_vtkio PUBLIC dem::core dem::caseio PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS dem_vtkio MODULES ${VTK_LIBRARIES})
