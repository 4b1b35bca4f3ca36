// Profiles averaged over time folders (ProfileAverage.hpp): means and standard errors by hand.

#include "Lattice.hpp"

#include "dem/post/ProfileAverage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace dem::post;

TEST(ProfileAverage, MeanAndStandardErrorByHand) {
    // 1, 2, 3, 4: mean 2.5, sample variance 5/3, standard error sqrt(5/3) / 2.
    auto const m = meanAndError({1.0, 2.0, 3.0, 4.0});
    EXPECT_DOUBLE_EQ(m.mean, 2.5);
    EXPECT_NEAR(m.error, std::sqrt(5.0 / 3.0) / 2.0, 1e-15);
    auto const one = meanAndError({7.0, std::numeric_limits<double>::quiet_NaN()});  // NaN left out
    EXPECT_DOUBLE_EQ(one.mean, 7.0);
    EXPECT_TRUE(std::isnan(one.error));
}

TEST(ProfileAverage, TwoFramesOfAPlugAverageLayerByLayer) {
    // The same lattice moving as a plug at 0.2 m/s, then at 0.6 m/s: the mean is 0.4 m/s with a
    // standard error |0.6 - 0.2| / 2 (two values a, b: s = |a - b| / sqrt 2, error s / sqrt 2).
    double const d = 1e-3, g = 9.81;
    int const n = 3;
    auto const box = dem::test::periodicCell(n, d);
    LayerProfileSettings settings;
    settings.nLayers = 5;
    std::vector<FrameProfile> frames;
    for (double speed : {0.2, 0.6}) {
        auto p = dem::test::simpleCubic(n, 5, d);
        for (dem::Index i = n * n; i < p.size(); ++i) p.velocity(0, i) = speed;
        frames.push_back(profileFrame(p, nullptr, box, g, settings, speed * 10));
    }
    auto const a = averageProfiles(frames, settings);
    ASSERT_EQ(a.layers.size(), 5u);
    EXPECT_EQ(a.times, (std::vector<double>{2.0, 6.0}));
    double const unit = std::sqrt(g * d);
    for (auto const& layer : a.layers) {
        EXPECT_NEAR(layer.vx.mean, 0.4, 1e-12);
        EXPECT_NEAR(layer.vx.error, 0.2, 1e-12);
        EXPECT_NEAR(layer.vxNorm.mean, 0.4 / unit, 1e-10);
        EXPECT_NEAR(layer.packingFraction.mean, dem::test::simpleCubicPackingFraction, 1e-9);
        EXPECT_NEAR(layer.packingFraction.error, 0.0, 1e-12);
    }
    EXPECT_NEAR(a.surfaceVelocityNorm.mean, 0.4 / unit, 1e-10);
    EXPECT_FALSE(a.regions.boundaryFound);  // a plug: solid-like throughout
    EXPECT_NEAR(a.flowHeight.mean, 5 * d, 1e-9 * d);
}

TEST(ProfileAverage, FramesWithDifferentLayerCountsAreRefused) {
    double const d = 1e-3;
    auto const p = dem::test::simpleCubic(3, 4, d);
    auto const box = dem::test::periodicCell(3, d);
    LayerProfileSettings four, two;
    four.nLayers = 4;
    two.nLayers = 2;
    std::vector<FrameProfile> const frames{profileFrame(p, nullptr, box, 9.81, four), profileFrame(p, nullptr, box, 9.81, two)};
    EXPECT_THROW(averageProfiles(frames, four), std::invalid_argument);
    EXPECT_THROW(averageProfiles({}, four), std::invalid_argument);
}

}  // namespace
