# Force laws on prescribed geometry and the analytic references (docs/physics.md 3, 4.1, 4.5, 4.6, 6.1).
foreach(name ForceLawTest CollisionTimeTest)
  dem_add_test(contact ${name} dem::solver)
endforeach()
