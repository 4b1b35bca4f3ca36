# dem::tools: the work of the analysis applications (layerProfile, forcePdf, steadyState) and of the
# utilities that act on whole cases and studies (caseDict's checks with the applications' own
# readers, parameterStudy), over dem::app and dem::post; their mains are thin.
add_library(dem_tools src/CaseDict.cpp src/CaseFileCheck.cpp src/ParameterStudy.cpp src/LayerProfileRun.cpp src/ForcePdfRun.cpp
            src/SteadyStateRun.cpp)
add_library(dem::tools ALIAS dem_tools)
target_include_directories(dem_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_tools PUBLIC dem::application dem::post dem::vtkio)
