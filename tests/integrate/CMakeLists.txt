dem_add_test(integrate BinaryCollisionTest dem::solver)
