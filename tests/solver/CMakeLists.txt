# The time loop on a small tilted scene (physics.md 8, smoke level).
dem_add_test(solver ChuteStartTest dem::solver)
