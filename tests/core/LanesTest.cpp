// lanes::exp against std::exp (glibc's, correctly rounded in practice): within an ulp in every
// lane, over the capillary force's range (-60 .. 0: a bridge's gap over its decay length) and
// over the whole normal range, with 0 below -708, +inf above 709.78 and exactly 1 at 0;
// lanes::sqrt bit for bit std::sqrt in every lane; lanes::rsqrt, rootAndInverse and sqrtRatio
// within a few ulps of the correctly rounded results (with AVX-512, from the hardware's estimate
// and Newton steps); and lanes::any.
#include "dem/simd/Lanes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace {

using dem::lanes::Real;
using dem::lanes::width;

/// Distance in units in the last place between two finite doubles of the same sign.
long long ulps(double a, double b) {
    std::int64_t ia = 0, ib = 0;
    std::memcpy(&ia, &a, sizeof a);
    std::memcpy(&ib, &b, sizeof b);
    return ia > ib ? ia - ib : ib - ia;
}

long long worstUlps(double low, double high, unsigned seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> u(low, high);
    long long worst = 0;
    for (int k = 0; k < 200000; ++k) {
        Real x;
        for (int l = 0; l < width; ++l) x[l] = u(random);
        Real const e = dem::lanes::exp(x);
        for (int l = 0; l < width; ++l) {
            long long const d = ulps(e[l], std::exp(x[l]));
            EXPECT_LE(d, 1) << "x = " << x[l];
            worst = std::max(worst, d);
        }
    }
    return worst;
}

TEST(Lanes, ExpIsWithinAnUlpOfStdExpOverTheBridgesRange) { EXPECT_LE(worstUlps(-60.0, 0.0, 3), 1); }

TEST(Lanes, ExpIsWithinAnUlpOfStdExpOverTheNormalRange) { EXPECT_LE(worstUlps(-708.0, 709.7, 4), 1); }

TEST(Lanes, ExpLimits) {
    Real x = dem::lanes::broadcast(0.0);
    x[0] = -800.0;
    x[width - 1] = 710.0;
    Real const e = dem::lanes::exp(x);
    EXPECT_EQ(e[0], 0.0);
    EXPECT_TRUE(std::isinf(e[width - 1]) && e[width - 1] > 0.0);
    for (int l = 1; l + 1 < width; ++l) EXPECT_EQ(e[l], 1.0);
    Real const tiny = dem::lanes::exp(dem::lanes::broadcast(-1e-300));
    for (int l = 0; l < width; ++l) EXPECT_EQ(tiny[l], 1.0);
}

TEST(Lanes, SqrtIsStdSqrtInEveryLane) {
    std::mt19937_64 random(5);
    // Over many decades, and the squared distances of grains in contact (about 1e-6 m^2).
    std::uniform_real_distribution<double> exponent(-30.0, 30.0), contact(0.5e-6, 2e-6);
    for (int k = 0; k < 100000; ++k) {
        Real x;
        for (int l = 0; l < width; ++l) x[l] = (k % 2 == 0) ? std::pow(10.0, exponent(random)) : contact(random);
        if (k == 0) x[0] = 0.0;
        Real const r = dem::lanes::sqrt(x);
        for (int l = 0; l < width; ++l) ASSERT_EQ(ulps(r[l], std::sqrt(x[l])), 0) << "x = " << x[l];
    }
}

/// x rounded to the nearest double from long double (64-bit mantissa): a reference with
/// one rounding more than the exact result, far below the ulps tested.
double nearest(long double x) { return static_cast<double>(x); }

/// Random lanes over 600 decades, with subnormals, and at contact distances (|r_ij|^2 ~ 1e-6 m^2).
Real randomLanes(std::mt19937_64& random, int k) {
    std::uniform_real_distribution<double> exponent(-300.0, 300.0), contact(0.5e-6, 2e-6), subnormal(1e-320, 2e-308);
    Real x;
    for (int l = 0; l < width; ++l) {
        x[l] = k % 3 == 0 ? std::pow(10.0, exponent(random)) : (k % 3 == 1 ? contact(random) : subnormal(random));
    }
    return x;
}

TEST(Lanes, RsqrtOfInfinityIsNotANumberInEveryBuild) {
    // An overflowed square (a trial force of kt 1e300) must fail the run's finiteness checks the
    // same way whatever the instruction set: not give 1/sqrt(inf) = 0, a silent zero force.
    double const inf = std::numeric_limits<double>::infinity();
    Real const y = dem::lanes::rsqrt(Real{} + inf);
    for (int l = 0; l < width; ++l) EXPECT_TRUE(std::isnan(y[l])) << l;
    EXPECT_TRUE(std::isnan(dem::lanes::rsqrt(inf)));
    EXPECT_EQ(dem::lanes::rsqrt(4.0), 0.5);
}

TEST(Lanes, RsqrtIsWithinFourUlpsInEveryLane) {
    std::mt19937_64 random(7);
    long long worst = 0;
    for (int k = 0; k < 300000; ++k) {
        Real const x = randomLanes(random, k);
        Real const y = dem::lanes::rsqrt(x);
        auto const [root, inverse] = dem::lanes::rootAndInverse(x);
        for (int l = 0; l < width; ++l) {
            long double const exact = std::sqrt(static_cast<long double>(x[l]));
            if (!std::isnormal(x[l])) {  // fewer bits: to 1e-15
                for (double const r : {y[l] * static_cast<double>(exact), inverse[l] * static_cast<double>(exact),
                                       root[l] / static_cast<double>(exact)}) {
                    ASSERT_NEAR(r, 1.0, 1e-15) << "x = " << x[l];
                }
                continue;
            }
            long long const u = std::max({ulps(y[l], nearest(1.0L / exact)), ulps(inverse[l], nearest(1.0L / exact)),
                                          ulps(root[l], nearest(exact))});
            ASSERT_LE(u, 4) << "x = " << x[l];
            worst = std::max(worst, u);
        }
    }
    RecordProperty("worstUlps", static_cast<int>(worst));
}

TEST(Lanes, SqrtRatioIsWithinSixUlpsInEveryLane) {
    long long worst = 0;
    std::mt19937_64 random(8);
    std::uniform_real_distribution<double> turn(1.0, 1.01);  // a spring's |s|^2 over its projection's
    for (int k = 0; k < 300000; ++k) {
        Real const b = randomLanes(random, k);
        Real a = b;
        for (int l = 0; l < width; ++l) a[l] = k % 2 == 0 ? b[l] * turn(random) : randomLanes(random, k + l)[0];
        if (k == 0) a[0] = 0.0;
        Real const r = dem::lanes::sqrtRatio(a, b);
        for (int l = 0; l < width; ++l) {
            double const expected = nearest(std::sqrt(static_cast<long double>(a[l]) / static_cast<long double>(b[l])));
            // Out of range (a / b overflows or is subnormal): not a turn's numbers.
            if (a[l] != 0.0 && !std::isnormal(a[l] / b[l])) continue;
            if ((a[l] != 0.0 && !std::isnormal(a[l])) || !std::isnormal(b[l])) {  // fewer bits: to 2e-15
                ASSERT_NEAR(r[l] / expected, 1.0, 2e-15) << "a = " << a[l] << " b = " << b[l];
                continue;
            }
            ASSERT_LE(ulps(r[l], expected), 6) << "a = " << a[l] << " b = " << b[l];
            worst = std::max(worst, ulps(r[l], expected));
        }
    }
    RecordProperty("worstUlps", static_cast<int>(worst));
}

TEST(Lanes, AnyIsTrueWhereOneLaneIs) {
    Real x = dem::lanes::broadcast(-1.0);
    EXPECT_FALSE(dem::lanes::any(x > 0.0));
    for (int l = 0; l < width; ++l) {
        Real y = x;
        y[l] = 1.0;
        EXPECT_TRUE(dem::lanes::any(y > 0.0)) << "lane " << l;
    }
}

}  // namespace
