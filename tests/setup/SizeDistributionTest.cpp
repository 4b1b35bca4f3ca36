// The packGenerator size law: diameters uniform by volume fraction on [dMin, dMax] (paper 2.2;
// docs/physics.md section 1: number density ~ d^-3, number mean <d> = 2/(1/dMin + 1/dMax)).

#include "dem/setup/SizeDistribution.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace {

using namespace dem::setup;

constexpr double dMin = 0.8e-3, dMax = 1.6e-3;  // the paper's Table 1 (dMax = 2 dMin)

/// Kolmogorov-Smirnov distance between the volume-weighted empirical CDF of d and the law's
/// volume CDF (d - dMin)/(dMax - dMin); also the effective sample size (sum v)^2 / sum v^2.
std::pair<double, double> volumeKolmogorovSmirnov(std::vector<double> d) {
    std::sort(d.begin(), d.end());
    double total = 0.0, total2 = 0.0;
    for (double x : d) {
        total += x * x * x;
        total2 += std::pow(x, 6);
    }
    double cumulative = 0.0, distance = 0.0;
    for (double x : d) {
        double const before = cumulative / total;
        cumulative += x * x * x;
        double const after = cumulative / total;
        double const law = volumeFractionBelow(x, dMin, dMax);
        distance = std::max({distance, std::abs(after - law), std::abs(before - law)});
    }
    return {distance, total * total / total2};
}

TEST(SizeDistribution, VolumeWeightedSizesFollowTheUniformByVolumeLaw) {
    Random random(12345);
    auto const d = volumeUniformDiameters(19628, dMin, dMax, random);  // the paper's N_g
    for (double x : d) {
        ASSERT_GE(x, dMin);
        ASSERT_LE(x, dMax);
    }
    auto const [distance, effective] = volumeKolmogorovSmirnov(d);
    // KS critical value at the 0.1 % level: 1.95 / sqrt(n).
    EXPECT_LT(distance, 1.95 / std::sqrt(effective)) << "D = " << distance << ", n_eff = " << effective;
}

TEST(SizeDistribution, TheKolmogorovSmirnovTestRejectsUniformByNumber) {
    // The same test must fail for diameters uniform by number (a wrong reading of the paper).
    Random random(12345);
    std::vector<double> d(19628);
    for (auto& x : d) x = random.uniform(dMin, dMax);
    auto const [distance, effective] = volumeKolmogorovSmirnov(d);
    EXPECT_GT(distance, 1.95 / std::sqrt(effective));
}

TEST(SizeDistribution, NumberMeanDiameterIsTheHarmonicMean) {
    Random random(7);
    auto const d = volumeUniformDiameters(200000, dMin, dMax, random);
    double const mean = std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
    EXPECT_NEAR(mean, 1.0667e-3, 3e-6);  // docs/physics.md 1: <d> = 2 dMin dMax/(dMin + dMax) = 1.0667 mm
}

TEST(SizeDistribution, SameSeedSameSizesOtherSeedOthers) {
    Random a(99), b(99), c(100);
    auto const da = volumeUniformDiameters(1000, dMin, dMax, a);
    auto const db = volumeUniformDiameters(1000, dMin, dMax, b);
    auto const dc = volumeUniformDiameters(1000, dMin, dMax, c);
    EXPECT_EQ(da, db);
    EXPECT_NE(da, dc);
}

}  // namespace
