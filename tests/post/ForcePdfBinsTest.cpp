// Force PDFs (ForcePdf.hpp, ForceSamples.hpp): each PDF integrates to 1 and matches hand-counted
// bins; contacts go to the region of their midpoint height; the summary counts and finds the
// strongest forces.

#include "dem/post/ForcePdf.hpp"
#include "dem/post/ForceSamples.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace dem::post;

ContactForce force(double normal, double tangential, dem::GrainId a = 1, dem::GrainId b = 2, bool bridge = false) {
    ContactForce c;
    c.normal = normal;
    c.tangential = tangential;
    c.ids = {a, b};
    c.bridge = bridge;
    return c;
}

TEST(ForcePdf, LinearBinsMatchAHandCountAndIntegrateToOne) {
    // Normal forces 2, 4, 6, -1, -3 and one exact 0 (left out); normalRange (-4 8) with 2 bins a
    // sign: tensile rows [-4,-2] and [-2,0] hold -3 and -1; compressive rows [0,4) and [4,8] hold
    // 2, and 4 and 6. N = 5 binned: pdf = 1/(5*2), 1/(5*2), 1/(5*4), 2/(5*4).
    ForceSamples s;
    s.solid = {force(2, 1, 1, 2, true), force(4, 0), force(6, 3.5, 7, 8), force(-1, 0.5), force(-3, 0, 3, 4, true),
               force(0, 0)};
    ForcePdfSettings settings;
    settings.bins = 2;
    settings.normalMin = -4;
    settings.normalMax = 8;
    settings.tangentialMin = 0;
    settings.tangentialMax = 4;
    auto const bins = forceBins(s, settings);
    auto const pdf = regionPdf(s.solid, bins);
    ASSERT_EQ(pdf.normal.size(), 4u);
    double const expectedLower[] = {-4, -2, 0, 4}, expectedUpper[] = {-2, 0, 4, 8}, expectedF[] = {-3, -1, 2, 6};
    double const expectedPdf[] = {0.1, 0.1, 0.05, 0.1};
    dem::Index const expectedCount[] = {1, 1, 1, 2};
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_DOUBLE_EQ(pdf.normal[k].lower, expectedLower[k]) << k;
        EXPECT_DOUBLE_EQ(pdf.normal[k].upper, expectedUpper[k]) << k;
        EXPECT_DOUBLE_EQ(pdf.normal[k].f, expectedF[k]) << k;
        EXPECT_EQ(pdf.normal[k].count, expectedCount[k]) << k;
        EXPECT_NEAR(pdf.normal[k].density, expectedPdf[k], 1e-15) << k;
    }
    EXPECT_NEAR(integral(pdf.normal), 1.0, 1e-15);
    // Tangential: 1, 3.5, 0.5 carry a force (three exact zeros do not); bins [0,2) and [2,4]:
    // counts 2 and 1, pdf 2/(3*2) and 1/(3*2).
    ASSERT_EQ(pdf.tangential.size(), 2u);
    EXPECT_EQ(pdf.tangential[0].count, 2);
    EXPECT_EQ(pdf.tangential[1].count, 1);
    EXPECT_NEAR(pdf.tangential[0].density, 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(integral(pdf.tangential), 1.0, 1e-15);

    auto const& sum = pdf.summary;
    EXPECT_EQ(sum.contacts, 6);
    EXPECT_EQ(sum.bridges, 2);
    EXPECT_EQ(sum.compressive, 3);
    EXPECT_EQ(sum.tensile, 2);
    EXPECT_EQ(sum.zeroNormal, 1);
    EXPECT_EQ(sum.normalBinned, 5);
    EXPECT_EQ(sum.tangentialCarrying, 3);
    EXPECT_DOUBLE_EQ(sum.meanCompressive, 4.0);
    EXPECT_DOUBLE_EQ(sum.meanTensile, -2.0);
    EXPECT_DOUBLE_EQ(sum.meanTangential, 5.0 / 3.0);
    EXPECT_DOUBLE_EQ(sum.strongestCompressive.f, 6.0);
    EXPECT_EQ(sum.strongestCompressive.ids, (std::array<dem::GrainId, 2>{7, 8}));
    EXPECT_DOUBLE_EQ(sum.strongestTensile.f, -3.0);
    EXPECT_EQ(sum.strongestTensile.ids, (std::array<dem::GrainId, 2>{3, 4}));
    EXPECT_DOUBLE_EQ(sum.strongestTangential.f, 3.5);
}

TEST(ForcePdf, AutomaticLinearBinsSpanTheDataOfBothRegions) {
    // No ranges: compressive bins from 0 to the largest compressive force of either region (8,
    // in the fluid), 4 bins of 2; the largest force lies in the last bin, closed at its top.
    ForceSamples s;
    s.solid = {force(1, 1), force(3, 1)};
    s.fluid = {force(8, 2), force(5, 1)};
    ForcePdfSettings settings;
    settings.bins = 4;
    auto const bins = forceBins(s, settings);
    EXPECT_EQ(bins.compressive, (std::vector<double>{0, 2, 4, 6, 8}));
    EXPECT_TRUE(bins.tensile.empty());  // no tensile force anywhere: no tensile bins
    auto const fluid = regionPdf(s.fluid, bins);
    ASSERT_EQ(fluid.normal.size(), 4u);
    EXPECT_EQ(fluid.normal[2].count, 1);  // 5 in [4, 6)
    EXPECT_EQ(fluid.normal[3].count, 1);  // 8 in [6, 8]
    EXPECT_NEAR(integral(fluid.normal), 1.0, 1e-15);
    auto const solid = regionPdf(s.solid, bins);
    EXPECT_NEAR(integral(solid.normal), 1.0, 1e-15);
    EXPECT_NEAR(integral(solid.tangential), 1.0, 1e-15);
}

TEST(ForcePdf, LogarithmicBinsGoByMagnitudeOnEachSide) {
    // smallestForce 1, normalRange (-100 100), 2 bins a sign: magnitude edges 1, 10, 100.
    // Compressive 0.5 (below), 2, 20, 50, 200 (above); tensile -3: N = 4 binned.
    ForceSamples s;
    s.solid = {force(0.5, 0), force(2, 0), force(20, 0), force(50, 0), force(200, 0), force(-3, 0)};
    ForcePdfSettings settings;
    settings.bins = 2;
    settings.binning = Binning::logarithmic;
    settings.normalMin = -100;
    settings.normalMax = 100;
    settings.smallestForce = 1;
    auto const pdf = regionPdf(s.solid, forceBins(s, settings));
    ASSERT_EQ(pdf.normal.size(), 4u);
    EXPECT_NEAR(pdf.normal[0].f, -std::sqrt(1000.0), 1e-12);  // [-100, -10]
    EXPECT_NEAR(pdf.normal[1].f, -std::sqrt(10.0), 1e-12);    // [-10, -1], holds -3
    EXPECT_EQ(pdf.normal[1].count, 1);
    EXPECT_NEAR(pdf.normal[1].density, 1.0 / (4 * 9.0), 1e-15);
    EXPECT_EQ(pdf.normal[2].count, 1);  // 2 in [1, 10)
    EXPECT_EQ(pdf.normal[3].count, 2);  // 20, 50 in [10, 100]
    EXPECT_NEAR(pdf.normal[3].density, 2.0 / (4 * 90.0), 1e-15);
    EXPECT_NEAR(integral(pdf.normal), 1.0, 1e-14);
    EXPECT_EQ(pdf.summary.normalBinned, 4);
    EXPECT_EQ(pdf.summary.compressive, 5);
    EXPECT_TRUE(pdf.tangential.empty());  // no tangential force and no range: no bins
}

TEST(ForcePdf, AnEmptyRegionGivesZeros) {
    ForceSamples s;
    s.solid = {force(1, 1)};
    auto const bins = forceBins(s, ForcePdfSettings{});
    auto const fluid = regionPdf(s.fluid, bins);
    ASSERT_EQ(fluid.normal.size(), 50u);
    EXPECT_EQ(integral(fluid.normal), 0.0);
    EXPECT_EQ(fluid.summary.contacts, 0);
}

TEST(ForcePdf, ContactsGoToTheRegionOfTheirMidpointHeight) {
    // Grains at heights 1, 3, 5, 7 mm; boundary at 4 mm: the pair (1, 3) has its midpoint at
    // 2 mm (fluid-like), (3, 5) at exactly 4 mm (solid-like: at or above the line), (5, 7) at 6 mm.
    dem::ParticleArrays p;
    p.resize(4);
    p.id = {10, 11, 12, 13};
    for (int i = 0; i < 4; ++i) {
        p.radius[i] = 1e-3;
        p.position.col(i) << 0.1 * i, 0, (1 + 2 * i) * 1e-3;
    }
    dem::ContactArrays c;
    c.resize(3);
    c.ids = {{10, 11}, {11, 12}, {12, 13}};
    c.normalForce << 2e-5, -4e-5, 6e-5;
    c.tangentialForce.setZero();
    c.tangentialForce.col(2) << 3e-5, 4e-5, 0;  // |f_t| = 5e-5
    double const unit = 2e-5;                   // <m> g
    auto const s = splitByRegion(p, c, 0.0, 4e-3, unit);
    ASSERT_EQ(s.fluid.size(), 1u);
    ASSERT_EQ(s.solid.size(), 2u);
    EXPECT_DOUBLE_EQ(s.fluid[0].normal, 1.0);
    EXPECT_DOUBLE_EQ(s.solid[0].normal, -2.0);
    EXPECT_DOUBLE_EQ(s.solid[1].tangential, 2.5);
    EXPECT_DOUBLE_EQ(s.solid[0].midpointZ, 4e-3);
    // With the boundary on the base (no fluid-like layer) every contact is solid-like.
    auto const all = splitByRegion(p, c, 4e-3, 4e-3, unit);
    EXPECT_EQ(all.solid.size(), 3u);
    EXPECT_TRUE(all.fluid.empty());
    c.ids[0] = {10, 99};
    EXPECT_THROW(splitByRegion(p, c, 0.0, 4e-3, unit), std::invalid_argument);
}

}  // namespace
