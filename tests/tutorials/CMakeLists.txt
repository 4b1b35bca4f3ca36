# Every tutorial's Allrun -test, in a fresh copy, as a user runs it (issue 8).
file(GLOB tutorialAllruns RELATIVE ${PROJECT_SOURCE_DIR}/tutorials ${PROJECT_SOURCE_DIR}/tutorials/*/Allrun)
foreach(allrun ${tutorialAllruns})
  get_filename_component(tutorial ${allrun} DIRECTORY)
  add_test(NAME tutorials:${tutorial}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR} ${tutorial})
  set_tests_properties(tutorials:${tutorial} PROPERTIES LABELS tutorials TIMEOUT 600)
endforeach()
