# Benchmarks: built with the project, run by hand (never in ctest). See etc/benchmark/.
find_package(benchmark REQUIRED)

add_executable(sceneBenchmark SceneBenchmark.cpp)
target_link_libraries(sceneBenchmark PRIVATE dem::solver dem::application)

add_executable(microBenchmarks MicroBenchmarks.cpp)
target_link_libraries(microBenchmarks PRIVATE dem::solver dem::application benchmark::benchmark)

if(TARGET OpenMP::OpenMP_CXX)
  target_link_libraries(sceneBenchmark PRIVATE OpenMP::OpenMP_CXX)
  target_link_libraries(microBenchmarks PRIVATE OpenMP::OpenMP_CXX)
endif()

# roofline: the host's peak flops and bandwidth, and the laws' flops per contact (docs/performance.md).
add_executable(roofline Roofline.cpp)
target_link_libraries(roofline PRIVATE dem::contact)

add_executable(workPrecision WorkPrecision.cpp)
target_link_libraries(workPrecision PRIVATE dem::solver)

# ghostCounts: the ghosts a decomposition of the chute would exchange (docs/studies/decomposition).
add_executable(ghostCounts GhostCounts.cpp)
target_link_libraries(ghostCounts PRIVATE dem::application dem::setup)

# ghostExchange: one ghost exchange and one agreement on loopback MPI, by ghost count
# (mpirun -np 2; docs/performance.md, the projection past two cores).
if(TARGET MPI::MPI_CXX)
  add_executable(ghostExchange GhostExchange.cpp)
  target_link_libraries(ghostExchange PRIVATE MPI::MPI_CXX)
endif()
