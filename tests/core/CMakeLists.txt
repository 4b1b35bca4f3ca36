dem_add_test(core SampleMeansTest dem::core)
dem_add_test(core LanesTest dem::simd)
