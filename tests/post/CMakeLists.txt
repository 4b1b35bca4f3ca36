# Tests of libs/post on hand-made configurations with known answers (issue 5). Run with
# `ctest -L post`.
foreach(name SphereSlabTest FlowExtentTest LayerAveragesTest SolidFluidBoundaryTest ProfileAverageTest
             HistogramTest ForcePdfBinsTest PlainTableTest BagnoldFitTest SteadyStateTest)
  dem_add_test(post ${name} dem::post)
  target_include_directories(test_post_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
