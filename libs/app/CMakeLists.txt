# The glue between a case directory and the libraries: dictionaries into laws, settings and a
# scene; frames into time folders. The applications are thin mains over it.
add_library(dem_app src/CaseSettings.cpp src/SceneIO.cpp src/StabilityReport.cpp src/FlowRun.cpp
            src/PackingRun.cpp src/BaseGlueRun.cpp src/Decomposition.cpp)
add_library(dem::application ALIAS dem_app)
target_include_directories(dem_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_app PUBLIC dem::solver dem::setup dem::caseio dem::vtkio)
