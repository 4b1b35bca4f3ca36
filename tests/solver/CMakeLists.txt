# The time loop on a small tilted scene (docs/physics.md 8, smoke level).
dem_add_test(solver ChuteStartTest dem::solver)
