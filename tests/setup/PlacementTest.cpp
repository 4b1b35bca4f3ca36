// Random placement, the geometric pre-compaction and the rough base of the sample preparation
// (issue 4): no overlaps, grains inside the box, the same seed gives the same packing, and the
// base leaves no hole wider than d_min.

#include "dem/core/Box.hpp"
#include "dem/setup/GeometricCompaction.hpp"
#include "dem/setup/RandomPlacement.hpp"
#include "dem/setup/RoughBase.hpp"
#include "dem/setup/SizeDistribution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace dem;
using namespace dem::setup;

constexpr double dMin = 0.8e-3, dMax = 1.6e-3;  // the paper's Table 1

/// Largest overlap over all pairs (brute force), over d_min; periodic in x, y when given.
double largestOverlap(ParticleArrays const& p, Box const& box = {}) {
    double worst = -1.0;
    for (Index i = 0; i < p.size(); ++i) {
        for (Index j = i + 1; j < p.size(); ++j) {
            double const gap = box.minimumImage(p.position.col(i) - p.position.col(j)).norm() - p.radius[i] - p.radius[j];
            worst = std::max(worst, -gap);
        }
    }
    return worst / (2.0 * p.radius.minCoeff());
}

double solidVolume(ParticleArrays const& p) {
    double v = 0.0;
    for (Index i = 0; i < p.size(); ++i) v += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    return v;
}

TEST(RandomPlacement, NoOverlapAndInsideTheBox) {
    Random random(3);
    auto const d = volumeUniformDiameters(600, dMin, dMax, random);
    Eigen::Vector3d const upper = Eigen::Vector3d::Constant(0.013);
    auto const p = randomPlacement(d, Eigen::Vector3d::Zero(), upper, random);
    EXPECT_LE(largestOverlap(p), 0.0);  // placed without overlap
    for (Index i = 0; i < p.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(p.position(a, i) - p.radius[i], 0.0);
            EXPECT_LE(p.position(a, i) + p.radius[i], upper[a]);
        }
    }
}

TEST(RandomPlacement, SameSeedSamePacking) {
    auto place = [](std::uint64_t seed) {
        Random random(seed);
        auto const d = volumeUniformDiameters(300, dMin, dMax, random);
        return randomPlacement(d, Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.012), random);
    };
    auto const a = place(5), b = place(5), c = place(6);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_NE(a.position, c.position);
}

TEST(GeometricCompaction, DensifiesWithoutOverlapBeyondItsTolerance) {
    Random random(11);
    auto const d = volumeUniformDiameters(400, dMin, dMax, random);
    Eigen::Vector3d upper = Eigen::Vector3d::Constant(0.0125);
    auto p = randomPlacement(d, Eigen::Vector3d::Zero(), upper, random);
    double const before = solidVolume(p) / upper.prod();
    double const tolerance = 5e-4;
    auto const result = compactGeometrically(p, Eigen::Vector3d::Zero(), upper, 0.7, tolerance);
    EXPECT_GT(result.packingFraction, before + 0.15);  // from a loose ~0.3 towards jamming (~0.55-0.64)
    EXPECT_NEAR(result.packingFraction, solidVolume(p) / upper.prod(), 1e-12);
    // GeometricCompaction.hpp: the final stretch by (1 + tolerance) opens every remaining overlap.
    EXPECT_LE(largestOverlap(p), 0.0);
    EXPECT_LE(result.largestOverlap, 0.0);
    for (Index i = 0; i < p.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_GE(p.position(a, i) - p.radius[i], -tolerance * dMin);
            EXPECT_LE(p.position(a, i) + p.radius[i], upper[a] + tolerance * dMin);
        }
    }
}

TEST(RoughBase, GlueDenseMonolayerWithoutOverlapOrWideHoles) {
    Random random(2);
    double const period = 0.0286, diameter = 1.6e-3;  // docs/physics.md 1: box ~ 28.6 mm; base of d_max grains
    auto const base = roughBase(period, period, diameter, 1.05, 0.025, random, 1000);
    Box const box{period, period};
    EXPECT_LE(largestOverlap(base, box), 0.0);
    for (Index i = 0; i < base.size(); ++i) {
        EXPECT_EQ(base.fixed[static_cast<std::size_t>(i)], 1);
        EXPECT_DOUBLE_EQ(base.position(2, i), diameter / 2);
        EXPECT_EQ(base.id[static_cast<std::size_t>(i)], 1000 + i);
    }
    // The widest hole, on a fine grid of the base plane.
    double const widest = widestHole(base, period, period, 120);
    EXPECT_LT(widest, dMin);             // issue 4: no hole wider than d_min
    EXPECT_LT(widest, 0.32 * diameter);  // RoughBase.hpp: below 0.32 d for spacing 1.05
    // Dense: the base covers at least 70 % of the plane (a touching triangular lattice: 90.7 %).
    double const covered = static_cast<double>(base.size()) * std::numbers::pi * diameter * diameter / 4 / (period * period);
    EXPECT_GT(covered, 0.70);
}

TEST(RoughBase, SmallPeriodsAreCoveredToo) {
    // A period of only 3.5 base grains (a 150-grain sample's box): the rows must still close up.
    for (double period : {5.69e-3, 5.0e-3, 7.3e-3, 8.44e-3}) {
        Random random(9);
        double const diameter = 1.6e-3;
        auto const base = roughBase(period, period * 1.01, diameter, 1.05, 0.025, random, 0);
        EXPECT_LE(largestOverlap(base, Box{period, period * 1.01}), 0.0) << period;
        EXPECT_LT(widestHole(base, period, period * 1.01, 120), 0.5 * diameter) << period;  // d_min = d_max / 2
    }
}

TEST(RoughBase, WidestHoleOfASquareLatticeIsItsDiagonalGap) {
    // Four grains of radius R on a square of side a (periodic cell 2a x 2a): the hole at the
    // centre of each square has diameter sqrt(2) a - 2 R (geometry).
    double const a = 2e-3, r = 0.6e-3;
    ParticleArrays p;
    p.resize(4);
    for (int k = 0; k < 4; ++k) {
        p.position.col(k) << (k % 2) * a, (k / 2) * a, 0.0;
        p.radius[k] = r;
    }
    // The grid (step 2e-5 m) misses the exact centre by half a diagonal: up to 2 x 1.42e-5 m.
    EXPECT_NEAR(widestHole(p, 2 * a, 2 * a, 200), std::sqrt(2.0) * a - 2 * r, 2.9e-5);
}

}  // namespace
