dem_add_test(boundary ServoWallsTest dem::boundary)
