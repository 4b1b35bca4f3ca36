# The neighbour list against a brute-force oracle, its pair state, and the pair loop's invariance
# under reordering (docs/developer/testing.md, "Oracles and invariances").
foreach(name VerletListTest ReorderInvarianceTest ThreadedPairLoopTest PairLoopOracleTest)
  dem_add_test(neighbour ${name} dem::solver)
endforeach()
