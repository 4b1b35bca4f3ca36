# The shell functions of etc/ (RunFunctions, CleanFunctions), exercised as an Allrun uses them.
add_test(NAME etc:RunAndCleanFunctions
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/RunAndCleanFunctionsTest.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(etc:RunAndCleanFunctions PROPERTIES LABELS etc)

# etc/diagnostics/bridgeVariants on a small sample (issue 8).
add_test(NAME etc:BridgeVariants
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/BridgeVariantsTest.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(etc:BridgeVariants PROPERTIES LABELS etc TIMEOUT 600)

# etc/benchmark/flowConvergence (the flow-level dt study, issue 6) on a small flowing case.
add_test(NAME etc:FlowConvergence
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/FlowConvergenceTest.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(etc:FlowConvergence PROPERTIES LABELS etc TIMEOUT 600)

# etc/plot/renderFrame: pictures of a time folder, and the soft failure where VTK cannot draw (issue 27).
add_test(NAME etc:RenderFrame
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/RenderFrameTest.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(etc:RenderFrame PROPERTIES LABELS etc TIMEOUT 600)
