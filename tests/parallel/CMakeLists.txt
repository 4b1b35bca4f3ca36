# wetFlowSolver -parallel under mpirun (built where CMake found MPI: libs/parallel).
if(TARGET dem::parallel)
  dem_add_test(parallel ParallelRunTest dem::application dem::post)
  add_dependencies(test_parallel_ParallelRunTest wetFlowSolver decomposeCase reconstructCase)
endif()
