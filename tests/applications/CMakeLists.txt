dem_add_test(applications WetFlowSolverTest dem::application)
dem_add_test(applications HelpTest dem::application)
# The tests run the executables in bin/, as a user's script would.
foreach(t WetFlowSolverTest HelpTest)
  add_dependencies(test_applications_${t} wetFlowSolver packGenerator baseGlue layerProfile forcePdf)
endforeach()
