# dem::post: the analysis of time folders (paper sections 3.1 and 3.2): layer profiles, the
# solid-like / fluid-like boundary, force PDFs; pure functions over ParticleArrays and
# ContactArrays, plus the plain-text outputs and the gnuplot call of layerProfile and forcePdf.
add_library(dem_post
  src/BagnoldFit.cpp
  src/BagnoldOutput.cpp
  src/CrossSection.cpp
  src/FlowExtent.cpp
  src/ForcePdf.cpp
  src/ForcePdfOutput.cpp
  src/ForcePdfSettings.cpp
  src/ForceSamples.cpp
  src/FrameProfile.cpp
  src/Gnuplot.cpp
  src/Histogram.cpp
  src/LayerAverages.cpp
  src/LayerProfileSettings.cpp
  src/PlainTable.cpp
  src/ProfileAverage.cpp
  src/ProfileOutput.cpp
  src/SampleMeans.cpp
  src/SolidFluidBoundary.cpp
  src/SphereSlab.cpp
  src/SteadyState.cpp
  src/SteadyStateOutput.cpp
  src/TimeSeries.cpp
  src/TouchingContacts.cpp)
add_library(dem::post ALIAS dem_post)
target_include_directories(dem_post PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dem_post PUBLIC dem::core dem::caseio)
