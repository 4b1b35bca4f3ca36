# The bad-input corpus (data/corpus.txt), run against the executables in bin/ as a user meets them.
dem_add_test(robustness BadInputCorpus dem::application)
add_dependencies(test_robustness_BadInputCorpus wetFlowSolver packGenerator baseGlue layerProfile caseDict parameterStudy)
dem_add_test(robustness FileSystemCases dem::application)
add_dependencies(test_robustness_FileSystemCases wetFlowSolver layerProfile forcePdf)
