// Steady-state detection (SteadyState.hpp) on hand-made series with known answers (docs/physics.md 7.1).

#include "dem/post/SteadyState.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using dem::post::detectSteadyState;
using dem::post::lineDrift;
using dem::post::SteadyCriterion;
using dem::post::SteadyStateSettings;

struct Series {
    std::vector<double> t, v;
};

/// f at t = 0 (the first row of energy.dat), then at the midpoints of `perWindow` equal steps in
/// each of `windows` unit windows (midpoint sampling: the window means are the exact integrals to
/// O(step^2), but for the one extra row at 0 in window 0), then at the end.
template <class F>
Series sample(F f, int windows, int perWindow) {
    Series s{{0.0}, {f(0.0)}};
    double const h = 1.0 / perWindow;
    for (int i = 0; i < windows * perWindow; ++i) {
        s.t.push_back((i + 0.5) * h);
        s.v.push_back(f((i + 0.5) * h));
    }
    s.t.push_back(windows);  // a last row at the end of the run, as energy.dat has
    s.v.push_back(f(windows));
    return s;
}

SteadyStateSettings unitWindows() {
    SteadyStateSettings s;
    s.windowLength = 1.0;
    return s;
}

SteadyStateSettings trendWindows() {
    auto s = unitWindows();
    s.criterion = SteadyCriterion::trend;
    return s;
}

/// Uniform noise of zero mean and unit standard deviation, from a fixed seed.
struct Noise {
    std::mt19937_64 engine;
    explicit Noise(unsigned seed) : engine(seed) {}
    double operator()() { return (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5) * std::sqrt(12.0); }
};

TEST(SteadyState, ExponentialRelaxationIsSteadyAtTheRightWindow) {
    // KE = 1 - exp(-t/T), T = 0.8, windows of 1: the window means are
    // m_k = 1 - T e^(-k/T) (1 - e^(-1/T)), whose relative changes are
    // 0.949, 0.140, 0.0351, 0.0097, 0.0028, ... for k = 1, 2, 3, 4, 5: below 2 % from k = 4 on.
    double const tau = 0.8;
    auto const ke = sample([&](double t) { return 1 - std::exp(-t / tau); }, 10, 1000);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    ASSERT_EQ(r.windows.size(), 10u);
    EXPECT_NEAR(r.windows[3].keChange, 0.0351, 1e-4);
    EXPECT_NEAR(r.windows[4].keChange, 0.0097, 1e-4);
    EXPECT_EQ(r.keWindow, 4);
    EXPECT_EQ(r.steadyWindow, 4);
    EXPECT_FALSE(r.hasBoundary);
    EXPECT_DOUBLE_EQ(r.startOf(r.steadyWindow), 4.0);
    EXPECT_DOUBLE_EQ(r.averageFrom, 4.0);
    EXPECT_FALSE(r.noiseLimited);
}

TEST(SteadyState, TheBoundaryMustAlsoStopForThreeWindows) {
    // Boundary b = 10 + 10 exp(-t), windows of 1: b_k = 10 + 6.32 e^(-k); the spread of three
    // windows k-2..k is 6.32 e^(-k) (e^2 - 1) = 40.4 e^(-k): 2.01 at k = 3, 0.74 at k = 4, so
    // with a tolerance of 1 it is stable from window 4. The KE (T = 0.8) is steady from 4 too;
    // with T = 0.5 (changes 0.054, 0.0069 at k = 2, 3) the KE is steady from 3 and the boundary decides.
    auto const b = sample([](double t) { return 10 + 10 * std::exp(-t); }, 10, 100);
    auto const ke = sample([](double t) { return 1 - std::exp(-t / 0.5); }, 10, 1000);
    auto const r = detectSteadyState(ke.t, ke.v, b.t, b.v, unitWindows());
    EXPECT_EQ(r.keWindow, 3);
    EXPECT_NEAR(r.windows[3].boundarySpread, 40.38 * std::exp(-3.0), 0.01);
    EXPECT_EQ(r.boundaryWindow, 4);
    EXPECT_EQ(r.steadyWindow, 4);
    EXPECT_TRUE(r.steady());
    // Averaged over windows 4..9: the mean of b_k = 10 + 6.32 e^(-k), by hand 10 + 6.32 (e^-4 + ... + e^-9) / 6.
    double sum = 0;
    for (int k = 4; k <= 9; ++k) sum += 10 + 10 * (1 - std::exp(-1.0)) * std::exp(-static_cast<double>(k));
    EXPECT_NEAR(r.steadyBoundary, sum / 6, 1e-4);
    EXPECT_GT(r.steadyBoundaryError, 0);
    // A tighter tolerance (0.5: 40.4 e^-5 = 0.27) moves it to window 5.
    auto tight = unitWindows();
    tight.boundaryTolerance = 0.5;
    EXPECT_EQ(detectSteadyState(ke.t, ke.v, b.t, b.v, tight).steadyWindow, 5);
}

TEST(SteadyState, RestBeforeTheFlowIsNotSteady) {
    // The paper's Fig. 3a: at rest (KE 0.01) until t = 3, then growing to 1: the flat start passes
    // the 2 % check pair by pair but is followed by growth, so it does not count.
    auto const ke = sample(
        [](double t) { return t < 3 ? 0.01 : 0.01 + 0.99 * (1 - std::exp(-(t - 3) / 0.5)); }, 12, 1000);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    EXPECT_TRUE(r.windows[1].keSteady);
    EXPECT_TRUE(r.windows[2].keSteady);
    EXPECT_FALSE(r.windows[3].keSteady);
    EXPECT_EQ(r.keWindow, 6);  // the relaxation from t = 3 is the T = 0.5 one above, 3 windows later
}

TEST(SteadyState, AFlowThatStopsIsArrestedNotSteady) {
    // KE = 0.15 exp(-t / 0.2) (a wet flow that stops, as the reduced study's 25 degrees did):
    // window means m_k = 0.15 (0.2) e^(-5k) (1 - e^(-5)) = 0.0298 e^(-5k): 0.0298, 2.0e-4, 1.4e-6, ...
    // below 1e-3 from window 1 on; the relative changes stay at e^-5 - 1 = -99 %, so never steady.
    auto const ke = sample([](double t) { return 0.15 * std::exp(-t / 0.2); }, 6, 1000);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    EXPECT_NEAR(r.windows[1].keMean, 0.15 * 0.2 * std::exp(-5.0) * (1 - std::exp(-5.0)), 1e-6);
    EXPECT_FALSE(r.steady());
    EXPECT_TRUE(r.arrested());
    EXPECT_EQ(r.arrestedWindow, 1);
    EXPECT_FALSE(r.neverFlowed);
    // A higher threshold (0.05) calls every window at rest: it never flowed, it did not stop.
    auto high = unitWindows();
    high.restThreshold = 0.05;
    auto const still = detectSteadyState(ke.t, ke.v, {}, {}, high);
    EXPECT_FALSE(still.arrested());
    EXPECT_TRUE(still.neverFlowed);
    // 0 turns the check off.
    auto off = unitWindows();
    off.restThreshold = 0.0;
    EXPECT_FALSE(detectSteadyState(ke.t, ke.v, {}, {}, off).arrested());
    // A flow that stops and starts again (the 27 degree run) is not arrested.
    auto const again = sample([](double t) { return t < 3 ? 0.15 * std::exp(-t / 0.2) : 0.5; }, 6, 1000);
    EXPECT_FALSE(detectSteadyState(again.t, again.v, {}, {}, unitWindows()).arrested());
    // The steady relaxation to 1 above is not arrested either.
    auto const flowing = sample([](double t) { return 1 - std::exp(-t / 0.8); }, 10, 1000);
    EXPECT_FALSE(detectSteadyState(flowing.t, flowing.v, {}, {}, unitWindows()).arrested());
}

TEST(SteadyState, NoisyRelaxationIsSteadyAtTheSameWindow) {
    // The T = 0.8 relaxation with 5 % noise on every sample, 10,000 samples per window: the window
    // means scatter by 5e-4, far below the margins (0.035 and 0.0097 against 0.02), so the answer
    // is still window 4, and the noise does not limit the test.
    std::mt19937_64 engine(3);
    auto const noise = [&] { return (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5) * std::sqrt(12.0); };
    auto const ke = sample([&](double t) { return (1 - std::exp(-t / 0.8)) * (1 + 0.05 * noise()); }, 10, 10000);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    EXPECT_EQ(r.keWindow, 4);
    EXPECT_FALSE(r.noiseLimited);
    EXPECT_NEAR(r.windows[9].keError, 0.05 / 100, 1e-4);
}

TEST(SteadyState, NoiseBeyondTheToleranceIsFlagged) {
    // A steady KE of 1 with 50 % noise and 20 samples per window: the window means scatter by
    // 0.11, the 2 % criterion cannot be resolved, and the result says so.
    std::mt19937_64 engine(5);
    auto const noise = [&] { return (static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5) * std::sqrt(12.0); };
    auto const ke = sample([&](double) { return 1 + 0.5 * noise(); }, 10, 20);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    EXPECT_TRUE(r.noiseLimited);
}

TEST(SteadyState, LineDriftByHand) {
    // y = 2 + 3x at x = 0..4: the change over the span is 12, exactly, with no residual.
    auto const exact = lineDrift({0, 1, 2, 3, 4}, {2, 5, 8, 11, 14});
    EXPECT_NEAR(exact.change, 12.0, 1e-12);
    EXPECT_NEAR(exact.changeError, 0.0, 1e-12);
    EXPECT_NEAR(exact.mean, 8.0, 1e-12);
    // (0, 0), (1, 2), (2, 1): slope 1/2, so a change of 1 over the span 2; the residuals -1/2, 1,
    // -1/2 give s^2 = 1.5 / (3 - 2), the slope's error sqrt(1.5 / 2) and the change's twice that,
    // sqrt(3).
    auto const three = lineDrift({0, 1, 2}, {0, 2, 1});
    EXPECT_NEAR(three.change, 1.0, 1e-12);
    EXPECT_NEAR(three.changeError, std::sqrt(3.0), 1e-12);
    // Too few points, or a single x: no line.
    EXPECT_TRUE(std::isnan(lineDrift({0, 1}, {0, 1}).change));
    EXPECT_TRUE(std::isnan(lineDrift({1, 1, 1}, {0, 1, 2}).change));
}

TEST(SteadyState, TrendCallsANoisyStationaryFlowSteady) {
    // A KE of 1 with 30 % noise, 50 samples per window, 30 windows: the window means scatter by
    // 0.3 / sqrt(50) = 4 %, twice the consecutive rule's 2 %, which cannot be met (noise-limited).
    // A line through 30 of them resolves a drift of 2 x 0.042 x 29 / sqrt(30 (30^2 - 1) / 12)
    // = 1.7 %, so the trend rule calls it steady from the first window, with no significant drift.
    Noise noise(11);
    auto const ke = sample([&](double) { return 1 + 0.3 * noise(); }, 30, 50);
    auto const consecutive = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    EXPECT_FALSE(consecutive.steady());
    EXPECT_TRUE(consecutive.noiseLimited);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, trendWindows());
    EXPECT_EQ(r.keWindow, 0);
    EXPECT_DOUBLE_EQ(r.averageFrom, 0.0);
    EXPECT_FALSE(r.noiseLimited);
    EXPECT_NEAR(r.averagedKETrendError, 0.042 * 29 / std::sqrt(30.0 * 899 / 12), 0.004);
    EXPECT_LE(std::abs(r.averagedKETrend), 2 * r.averagedKETrendError);
    EXPECT_NEAR(r.steadyKE, 1.0, 0.02);
    // The trend of every window to the end is reported, but not in the last five (too few).
    EXPECT_TRUE(std::isfinite(r.windows[24].keTrend));
    EXPECT_TRUE(std::isnan(r.windows[25].keTrend));
}

TEST(SteadyState, TrendWaitsForTheRampToEnd) {
    // KE = t / 5 up to t = 5, then 1 with 5 % noise (window means within 0.2 %): window means
    // 0.1, 0.3, 0.5, 0.7, 0.9, then 1. The fits from windows 0-3 drift significantly and by more
    // than 10 %. The fit from window 4 (0.9, then 15 windows of 1) drifts by hand by
    // S_xy / S_xx x 15 / mean = (0.75 / 340) x 15 / 0.99375 = 3.33 %, below the tolerance and
    // within two standard errors: steady from window 4. A tolerance of 3 % moves it to window 5.
    Noise noise(7);
    auto const ke = sample([&](double t) { return t < 5 ? t / 5 : 1 + 0.05 * noise(); }, 20, 1000);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, trendWindows());
    for (std::size_t k = 0; k <= 3; ++k) {
        EXPECT_GT(r.windows[k].keTrend, 2 * r.windows[k].keTrendError) << "window " << k;
        EXPECT_GT(r.windows[k].keTrend, 0.1) << "window " << k;
    }
    EXPECT_NEAR(r.windows[4].keTrend, 0.0333, 0.002);
    EXPECT_EQ(r.keWindow, 4);
    EXPECT_DOUBLE_EQ(r.averageFrom, 4.0);
    auto tight = trendWindows();
    tight.trendTolerance = 0.03;
    EXPECT_EQ(detectSteadyState(ke.t, ke.v, {}, {}, tight).keWindow, 5);
}

TEST(SteadyState, TrendRejectsARiseAndFallInsideTheSpan) {
    // KE = 1 + 0.5 sin(pi t / 20) over 20 windows: symmetric about the middle, so the line through
    // all of them has no slope (it alone would pass), but its halves rise and fall significantly;
    // from every later window the falling part makes the line or a half drift, so it is not steady.
    auto const ke = sample([](double t) { return 1 + 0.5 * std::sin(3.14159265358979 * t / 20); }, 20, 1000);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, trendWindows());
    EXPECT_NEAR(r.windows[0].keTrend, 0.0, 1e-3);
    EXPECT_LE(std::abs(r.windows[0].keTrend), 2 * r.windows[0].keTrendError);
    EXPECT_FALSE(r.windows[0].keTrendSteady);
    EXPECT_LT(r.windows[14].keTrend, -2 * r.windows[14].keTrendError);
    EXPECT_FALSE(r.steady());
    EXPECT_EQ(r.keWindow, -1);
}

TEST(SteadyState, TrendToleranceAndTheBoundary) {
    // A drift of 30 % over 20 windows under 30 % noise per window mean (60 % on each of 4
    // samples): over the second half the line's change has a standard error of about
    // 0.3 x 9 / sqrt(10 x 99 / 12) = 30 %, so the 15 % drift there is not significant, the fits
    // cannot resolve the 10 % tolerance, and the result is noise-limited, not steady.
    Noise noise(3);
    auto const noisy = sample([&](double t) { return (1 + 0.3 * (t / 20 - 0.5)) * (1 + 0.6 * noise()); }, 20, 4);
    auto const wild = detectSteadyState(noisy.t, noisy.v, {}, {}, trendWindows());
    EXPECT_NEAR(wild.averagedKETrendError, 0.3, 0.15);
    EXPECT_LE(std::abs(wild.averagedKETrend), 2 * wild.averagedKETrendError);
    EXPECT_TRUE(wild.noiseLimited);
    // The same drift without noise is significant: not steady, and not noise-limited either.
    auto const clean = sample([](double t) { return 1 + 0.3 * (t / 20 - 0.5); }, 20, 4);
    auto const drifting = detectSteadyState(clean.t, clean.v, {}, {}, trendWindows());
    EXPECT_FALSE(drifting.steady());
    EXPECT_FALSE(drifting.noiseLimited);
    // Windows 10-19: centres 10.5 to 19.5, a change of 0.3 x 9 / 20 on a mean of 1 + 0.3 x (15 / 20 - 0.5).
    EXPECT_NEAR(drifting.averagedKETrend, 0.3 * 9 / 20 / (1 + 0.3 * (15.0 / 20 - 0.5)), 1e-6);
    // A still KE with a boundary that climbs by 3 <d> over the run: not steady by the boundary
    // (tolerance 1 <d>); with a still boundary it is steady from the first window.
    Noise other(5);
    auto const ke = sample([&](double) { return 1 + 0.05 * other(); }, 12, 1000);
    auto const climbing = sample([&](double t) { return 8 + 0.25 * t + 0.01 * other(); }, 12, 10);
    auto const r = detectSteadyState(ke.t, ke.v, climbing.t, climbing.v, trendWindows());
    EXPECT_EQ(r.keWindow, 0);
    EXPECT_EQ(r.boundaryWindow, -1);
    EXPECT_FALSE(r.steady());
    EXPECT_NEAR(r.windows[0].boundaryTrend, 0.25 * 11, 0.01);  // centres 0.5 to 11.5
    auto const still = sample([&](double) { return 8 + 0.5 * other(); }, 12, 10);
    auto const s = detectSteadyState(ke.t, ke.v, still.t, still.v, trendWindows());
    EXPECT_EQ(s.boundaryWindow, 0);
    EXPECT_EQ(s.steadyWindow, 0);
    EXPECT_NEAR(s.steadyBoundary, 8.0, 0.1);
    EXPECT_LE(std::abs(s.averagedBoundaryTrend), 1.0);
}

TEST(SteadyState, TooShortAndBadInput) {
    // Less than two windows: nothing can be compared, so not steady.
    auto const ke = sample([](double) { return 1.0; }, 1, 10);
    auto const r = detectSteadyState(ke.t, ke.v, {}, {}, unitWindows());
    EXPECT_EQ(r.windows.size(), 1u);
    EXPECT_FALSE(r.steady());
    EXPECT_TRUE(std::isnan(r.startOf(-1)));
    // A run still drifting at its end is not steady.
    auto const growing = sample([](double t) { return 1 + t; }, 6, 10);
    auto const drifting = detectSteadyState(growing.t, growing.v, {}, {}, unitWindows());
    EXPECT_FALSE(drifting.steady());
    EXPECT_DOUBLE_EQ(drifting.averageFrom, 3.0);  // the fallback: the second half of the run, 0 to 6
    auto bad = unitWindows();
    bad.windowLength = 0;
    EXPECT_THROW(detectSteadyState(ke.t, ke.v, {}, {}, bad), std::invalid_argument);
    EXPECT_THROW(detectSteadyState({}, {}, {}, {}, unitWindows()), std::invalid_argument);
    EXPECT_THROW(detectSteadyState({1, 0}, {1, 1}, {}, {}, unitWindows()), std::invalid_argument);
    EXPECT_THROW(detectSteadyState({0, 1}, {1}, {}, {}, unitWindows()), std::invalid_argument);
    auto few = trendWindows();
    few.trendWindows = 2;
    EXPECT_THROW(detectSteadyState(ke.t, ke.v, {}, {}, few), std::invalid_argument);
    auto loose = trendWindows();
    loose.trendTolerance = 0;
    EXPECT_THROW(detectSteadyState(ke.t, ke.v, {}, {}, loose), std::invalid_argument);
    // Fewer windows than a trend needs: not steady by the trend rule either.
    auto const five = sample([](double) { return 1.0; }, 5, 10);
    EXPECT_FALSE(detectSteadyState(five.t, five.v, {}, {}, trendWindows()).steady());
}

}  // namespace
