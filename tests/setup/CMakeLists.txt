dem_add_test(setup SizeDistributionTest dem::setup)
dem_add_test(setup PlacementTest dem::setup)
dem_add_test(setup CompactionStagesTest dem::setup)
