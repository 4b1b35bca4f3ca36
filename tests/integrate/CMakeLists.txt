# Two-grain and one-grain scenes integrated in time against analytic results (docs/physics.md 4, 8).
foreach(name BinaryCollisionTest ObliqueImpactTest InclineTest LiquidBridgeTest VelocityVerletBlocksTest HertzMindlinTest WillettBridgeTest RollingResistanceTest)
  dem_add_test(integrate ${name} dem::solver)
endforeach()
