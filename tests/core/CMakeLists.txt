dem_add_test(core SampleMeansTest dem::core)
