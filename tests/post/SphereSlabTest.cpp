// The exact volume of a sphere inside a slab (issue 5): a sphere cut by a slab gives the cap
// volume pi h^2 (3R - h) / 3 (the textbook formula, written out here independently).

#include "dem/post/SphereSlab.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace {

using namespace dem::post;
constexpr double pi = std::numbers::pi;

double sphere(double r) { return 4.0 / 3.0 * pi * r * r * r; }
double cap(double r, double h) { return pi * h * h * (3.0 * r - h) / 3.0; }  // spherical cap, height h

TEST(SphereSlab, CapVolumeIsTheTextbookFormula) {
    double const r = 0.8e-3;  // d_max / 2 of the paper's Table 1
    for (double h : {0.0, 0.1e-3, 0.4e-3, 0.8e-3, 1.2e-3, 1.6e-3}) {
        EXPECT_NEAR(capVolume(r, h), cap(r, h), 1e-15 * sphere(r)) << h;
    }
    EXPECT_NEAR(capVolume(r, r), sphere(r) / 2, 1e-15 * sphere(r));  // the half sphere
    EXPECT_EQ(capVolume(r, -1.0), 0.0);                               // clamped
    EXPECT_NEAR(capVolume(r, 5.0), sphere(r), 1e-15 * sphere(r));
}

TEST(SphereSlab, ASphereCutByASlabGivesTheCapVolume) {
    double const r = 0.5e-3, zc = 2e-3;
    for (double h : {0.05e-3, 0.3e-3, 0.5e-3, 0.77e-3, 0.99e-3}) {
        // A slab from below the sphere up to height h above its bottom holds the lower cap of height h.
        EXPECT_NEAR(sphereVolumeInSlab(zc, r, 0.0, zc - r + h), cap(r, h), 1e-14 * sphere(r)) << h;
        // A slab from h below its top to far above holds the upper cap.
        EXPECT_NEAR(sphereVolumeInSlab(zc, r, zc + r - h, 1.0), cap(r, h), 1e-14 * sphere(r)) << h;
    }
}

TEST(SphereSlab, ASlabInsideTheSphereIsTheWholeLessTwoCaps) {
    double const r = 1e-3, zc = -0.3e-3;
    double const lower = zc - 0.6e-3, upper = zc + 0.25e-3;  // caps of heights 0.4 and 0.75 mm cut off
    EXPECT_NEAR(sphereVolumeInSlab(zc, r, lower, upper), sphere(r) - cap(r, 0.4e-3) - cap(r, 0.75e-3),
                1e-14 * sphere(r));
}

TEST(SphereSlab, SlabsThatMissTheSphereHoldNothingAndSlabsAddUp) {
    double const r = 0.4e-3, zc = 1e-3;
    EXPECT_EQ(sphereVolumeInSlab(zc, r, 2e-3, 3e-3), 0.0);
    // Touching from below: nothing, to round-off (exactly 0 without fused multiply-adds; 1e-17
    // of the sphere with them, -DDEM_NATIVE=ON).
    EXPECT_NEAR(sphereVolumeInSlab(zc, r, -1e-3, zc - r), 0.0, 1e-15 * sphere(r));
    EXPECT_NEAR(sphereVolumeInSlab(zc, r, -1.0, 1.0), sphere(r), 1e-15 * sphere(r));
    // Ten adjacent slabs across the sphere hold all of it, each grain counted once.
    double total = 0.0;
    for (int k = 0; k < 10; ++k) total += sphereVolumeInSlab(zc, r, 0.55e-3 + k * 0.1e-3, 0.65e-3 + k * 0.1e-3);
    EXPECT_NEAR(total, sphere(r), 1e-14 * sphere(r));
    EXPECT_NEAR(sphereFractionInSlab(zc, r, zc, 5.0), 0.5, 1e-14);
}

}  // namespace
