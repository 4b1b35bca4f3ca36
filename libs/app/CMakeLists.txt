# The glue between a case directory and the libraries: dictionaries into laws, settings and a
# scene; frames into time folders. The applications are thin mains over it.
add_library(dem_app src/CaseSettings.cpp src/SceneIO.cpp src/StabilityReport.cpp src/FlowRun.cpp
            src/PackingRun.cpp src/BaseGlueRun.cpp src/Decomposition.cpp src/InstructionSet.cpp)
add_library(dem::application ALIAS dem_app)
target_include_directories(dem_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_app PUBLIC dem::solver dem::setup dem::caseio dem::vtkio)
# What InstructionSet.cpp reports and chooses from: a level's variant, a native build, or a
# portable one with its variants (best first).
if(DEM_INSTRUCTION_SET_LEVEL)
  set_property(SOURCE src/InstructionSet.cpp APPEND PROPERTY COMPILE_DEFINITIONS DEM_INSTRUCTION_SET_LEVEL="${DEM_INSTRUCTION_SET_LEVEL}")
elseif(DEM_NATIVE_ACTIVE)
  set_property(SOURCE src/InstructionSet.cpp APPEND PROPERTY COMPILE_DEFINITIONS DEM_NATIVE_BUILD=1)
elseif(DEM_VARIANTS_BUILT)
  set(dem_best_first ${DEM_VARIANTS_BUILT})
  list(SORT dem_best_first ORDER DESCENDING)
  string(REPLACE ";" "," dem_best_first "${dem_best_first}")
  set_property(SOURCE src/InstructionSet.cpp APPEND PROPERTY COMPILE_DEFINITIONS DEM_INSTRUCTION_SET_VARIANTS="${dem_best_first}")
endif()
