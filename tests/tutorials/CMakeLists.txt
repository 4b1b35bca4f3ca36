# Every tutorial's Allrun -test, in a fresh copy, as a user runs it (issue 8).
file(GLOB tutorialAllruns RELATIVE ${PROJECT_SOURCE_DIR}/tutorials ${PROJECT_SOURCE_DIR}/tutorials/*/Allrun)
foreach(allrun ${tutorialAllruns})
  get_filename_component(tutorial ${allrun} DIRECTORY)
  add_test(NAME tutorials:${tutorial}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR} ${tutorial})
  set_tests_properties(tutorials:${tutorial} PROPERTIES LABELS tutorials TIMEOUT 600)
endforeach()
# The wet study decomposed: each angle on two MPI processes (decomposeCase, mpirun, reconstructCase).
if(TARGET dem::parallel)
  add_test(NAME tutorials:wetInclinedPlane-parallel
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR} wetInclinedPlane -parallel 2)
  set_tests_properties(tutorials:wetInclinedPlane-parallel PROPERTIES LABELS "tutorials;parallel" TIMEOUT 900)
endif()
# The sensitivity study of the wet tutorial, shortened: parameterStudy over five variants and three angles.
add_test(NAME tutorials:wetInclinedPlane-sensitivity
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR} wetInclinedPlane -sensitivity)
set_tests_properties(tutorials:wetInclinedPlane-sensitivity PROPERTIES LABELS tutorials TIMEOUT 900)
