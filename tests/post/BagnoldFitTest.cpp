// The Bagnold fit (BagnoldFit.hpp) on hand-made profiles with known answers (docs/physics.md 4.7).

#include "dem/post/BagnoldFit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using dem::post::fitBagnold;

/// Layer centres of a flow of height h cut into `layers` equal layers.
std::vector<double> centres(double h, int layers) {
    std::vector<double> z;
    for (int k = 0; k < layers; ++k) z.push_back((k + 0.5) * h / layers);
    return z;
}

/// Standard normal numbers from std::mt19937_64 (whose sequence the standard fixes) by Box-Muller,
/// so the noise is the same with every standard library.
class Normal {
public:
    explicit Normal(std::uint64_t seed) : engine_(seed) {}
    double operator()() {
        double const u1 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
        double const u2 = (static_cast<double>(engine_() >> 11) + 0.5) * 0x1.0p-53;
        return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    }

private:
    std::mt19937_64 engine_;
};

TEST(BagnoldFit, ExactBagnoldProfileGivesThreeHalvesAndItsAmplitude) {
    // v = A [H^1.5 - (H - z)^1.5], H = 22, A = 0.0625, 20 layers, 2 left out at each boundary.
    double const h = 22, a = 0.0625;
    auto const z = centres(h, 20);
    std::vector<double> v;
    for (double x : z) v.push_back(a * (std::pow(h, 1.5) - std::pow(h - x, 1.5)));
    auto const fit = fitBagnold(z, v, h, 2.0);
    // Centres 0.55, 1.65, ..., 21.45: those in [2, 20] are 2.75 ... 19.25, 16 of them.
    EXPECT_EQ(fit.points, 16);
    EXPECT_NEAR(fit.zFrom, 2.75, 1e-12);
    EXPECT_NEAR(fit.zTo, 19.25, 1e-12);
    EXPECT_NEAR(fit.amplitude, a, 1e-13);
    EXPECT_NEAR(fit.amplitudeError, 0, 1e-12);
    EXPECT_NEAR(fit.exponent, 1.5, 1e-9);
    EXPECT_NEAR(fit.coefficient, a, 1e-9);
    EXPECT_NEAR(fit.surfaceVelocity, a * std::pow(h, 1.5), 1e-8);
    EXPECT_NEAR(fit.baseVelocity(), 0, 1e-8);
    EXPECT_LT(fit.rms, 1e-10);
    EXPECT_NEAR(fit.freeAt(10), a * (std::pow(h, 1.5) - std::pow(12.0, 1.5)), 1e-8);
}

TEST(BagnoldFit, LinearProfileGivesExponentOneWithItsSlip) {
    // v = 0.3 + 0.05 z = vs - C (H - z) with vs = 0.3 + 0.05 H, C = 0.05, n = 1; slip 0.3 at the base.
    double const h = 15;
    auto const z = centres(h, 20);
    std::vector<double> v;
    for (double x : z) v.push_back(0.3 + 0.05 * x);
    auto const fit = fitBagnold(z, v, h, 2.0);
    EXPECT_NEAR(fit.exponent, 1.0, 1e-9);
    EXPECT_NEAR(fit.coefficient, 0.05, 1e-9);
    EXPECT_NEAR(fit.baseVelocity(), 0.3, 1e-8);
    // The 3/2 law cannot follow a straight line: its residual is far from zero.
    EXPECT_GT(fit.amplitudeRms, 1e-2);
}

TEST(BagnoldFit, NoisyProfileErrorBarsMatchTheScatter) {
    // 300 noisy copies of a Bagnold profile (noise 2 % of the surface velocity): the fitted n
    // scatters around 1.5, and the standard error the fit reports matches that scatter.
    double const h = 22, a = 0.05, sigma = 0.02 * a * std::pow(h, 1.5);
    auto const z = centres(h, 40);
    Normal noise(8);
    int const copies = 300;
    double sum = 0, squares = 0, reported = 0, amplitudes = 0;
    for (int c = 0; c < copies; ++c) {
        std::vector<double> v;
        for (double x : z) v.push_back(a * (std::pow(h, 1.5) - std::pow(h - x, 1.5)) + sigma * noise());
        auto const fit = fitBagnold(z, v, h, 2.0);
        sum += fit.exponent;
        squares += fit.exponent * fit.exponent;
        reported += fit.exponentError;
        amplitudes += fit.amplitude;
    }
    double const mean = sum / copies, scatter = std::sqrt((squares - copies * mean * mean) / (copies - 1));
    double const meanError = reported / copies;
    EXPECT_NEAR(mean, 1.5, 3 * scatter / std::sqrt(copies) + 0.01);
    EXPECT_NEAR(meanError / scatter, 1.0, 0.2);
    EXPECT_GT(scatter, 0.01);  // the noise does move n: the test has teeth
    EXPECT_NEAR(amplitudes / copies, a, 0.01 * a);
}

TEST(BagnoldFit, TooFewPointsOrBadInputIsRefused) {
    auto const z = centres(6, 6);  // centres 0.5 ... 5.5: only 2.5 and 3.5 are 2 from both ends
    std::vector<double> const v(z.size(), 1.0);
    EXPECT_THROW(fitBagnold(z, v, 6, 2.0), std::invalid_argument);
    EXPECT_NO_THROW(fitBagnold(z, v, 6, 0.5));
    EXPECT_THROW(fitBagnold(z, std::vector<double>(3, 1.0), 6, 0.5), std::invalid_argument);
    EXPECT_THROW(fitBagnold(z, v, 0, 0.5), std::invalid_argument);
    EXPECT_THROW(fitBagnold(z, v, 6, -1), std::invalid_argument);
    auto withNan = v;
    withNan[3] = std::nan("");
    EXPECT_THROW(fitBagnold(z, withNan, 6, 0.5), std::invalid_argument);
}

TEST(BagnoldFit, AnExclusionThatLeavesNothingSaysSoWithoutAnInvertedRange) {
    auto const z = centres(3, 3);
    std::vector<double> const v(z.size(), 1.0);
    try {
        (void)fitBagnold(z, v, 3, 2.0);  // 2 <d> off each end of a 3 <d> flow: nothing between
        FAIL() << "a fit with nothing to fit succeeded";
    } catch (std::invalid_argument const& e) {
        std::string const message = e.what();
        EXPECT_NE(message.find("leaves nothing to fit"), std::string::npos) << message;
        EXPECT_EQ(message.find("between 2 and 1"), std::string::npos) << message;
    }
}

}  // namespace
