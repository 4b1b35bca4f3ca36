# The neighbour list against a brute-force oracle, its pair state, and the pair loop's invariance
# under reordering (architecture.md "Cabana / HOOMD tests").
foreach(name VerletListTest ReorderInvarianceTest ThreadedPairLoopTest PairLoopOracleTest)
  dem_add_test(neighbour ${name} dem::solver)
endforeach()
