// Histograms and their bins (Histogram.hpp), counted by hand.

#include "dem/post/Histogram.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace dem::post;

TEST(Histogram, LinearEdgesHaveEqualWidths) {
    auto const e = binEdges(-2.0, 6.0, 4, Binning::linear);
    EXPECT_EQ(e, (std::vector<double>{-2.0, 0.0, 2.0, 4.0, 6.0}));
    EXPECT_DOUBLE_EQ(binCentre(2.0, 4.0, Binning::linear), 3.0);
}

TEST(Histogram, LogarithmicEdgesHaveEqualRatios) {
    auto const e = binEdges(1e-2, 1e2, 4, Binning::logarithmic);
    ASSERT_EQ(e.size(), 5u);
    for (std::size_t k = 0; k < e.size(); ++k) EXPECT_NEAR(e[k], std::pow(10.0, -2.0 + static_cast<double>(k)), 1e-12 * e[k]);
    EXPECT_NEAR(binCentre(1.0, 100.0, Binning::logarithmic), 10.0, 1e-13);  // geometric mean
    EXPECT_THROW(binEdges(0.0, 1.0, 3, Binning::logarithmic), std::invalid_argument);
    EXPECT_THROW(binEdges(1.0, 1.0, 3, Binning::linear), std::invalid_argument);
    EXPECT_THROW(binEdges(0.0, 1.0, 0, Binning::linear), std::invalid_argument);
}

TEST(Histogram, CountsMatchAHandCount) {
    // Bins [0,1) [1,2) [2,3]: 0 and 0.5 in the first; 1 (an edge goes up) and 1.99 in the second;
    // 2.5 and 3 (the top edge belongs to the last bin) in the third; -0.1 below, 3.01 above, NaN skipped.
    double const nan = std::numeric_limits<double>::quiet_NaN();
    auto const h = histogram({0.0, 0.5, 1.0, 1.99, 2.5, 3.0, -0.1, 3.01, nan}, binEdges(0.0, 3.0, 3, Binning::linear));
    EXPECT_EQ(h.counts, (std::vector<dem::Index>{2, 2, 2}));
    EXPECT_EQ(h.below, 1);
    EXPECT_EQ(h.above, 1);
    EXPECT_EQ(h.inside(), 6);
}

}  // namespace
