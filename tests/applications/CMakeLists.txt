dem_add_test(applications WetFlowSolverTest dem::application)
dem_add_test(applications HelpTest dem::application)
dem_add_test(applications SamplePreparationTest dem::application)
dem_add_test(applications DecompositionTest dem::application)
# The tests run the executables in bin/, as a user's script would.
foreach(t WetFlowSolverTest HelpTest SamplePreparationTest DecompositionTest)
  add_dependencies(test_applications_${t} wetFlowSolver packGenerator baseGlue layerProfile forcePdf steadyState
                   decomposeCase reconstructCase caseDict parameterStudy)
endforeach()
# layerProfile, forcePdf and steadyState on hand-made lattice cases (tests/post/LatticeCase.hpp).
foreach(t LayerProfileTest ForcePdfTest AnalysisToolsTest)
  dem_add_test(applications ${t} dem::application dem::post)
  target_include_directories(test_applications_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests/post)
  add_dependencies(test_applications_${t} layerProfile forcePdf steadyState)
endforeach()
# caseDict and parameterStudy on hand-written cases and a small settled sample.
foreach(t CaseDictTest ParameterStudyTest)
  dem_add_test(applications ${t} dem::application)
  add_dependencies(test_applications_${t} caseDict parameterStudy packGenerator baseGlue wetFlowSolver layerProfile steadyState)
endforeach()
