// Two grains joined by a liquid bridge, integrated in time, against the closed forms of
// docs/physics.md 4.5 (capillary equilibrium and pull-apart energy) and 4.6.2 (viscous separation);
// docs/physics.md 8 items 10-12.

#include "PairTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ostream>
#include <numbers>

namespace {

using namespace dem;
using namespace dem::test;

struct PairCase {
    char const* name;
    double di, dj;
    double tableWork;    ///< W_cap of docs/physics.md 2.2 [J]
    double tableEscape;  ///< sqrt(2 W_cap / m_eff) of docs/physics.md 2.2 [m/s]
};

/// gtest and ctest name a case by its pair.
void PrintTo(PairCase const& c, std::ostream* os) { *os << c.name; }

// docs/physics.md 2.2 table (W_cap column) and the escape speeds below it.
PairCase const pairCases[] = {
    {"ss", smallDiameter, smallDiameter, 2.197e-9, 0.112},
    {"sl", smallDiameter, largeDiameter, 2.089e-9, 0.082},
    {"ll", largeDiameter, largeDiameter, 3.348e-9, 0.049},
};

/// W_cap = kappa R lambda (1 - exp(-d_rupt/lambda)) (docs/physics.md 2.2), from the library's lambda.
double capillaryWork(double di, double dj) {
    auto const c = capillaryPart();
    double const lambda = c.decayLength(di / 2, dj / 2);
    return kappa * std::sqrt(di * dj / 4) * lambda * (1.0 - std::exp(-c.ruptureDistance / lambda));
}

/// A bonded pair (a bridge formed at an earlier contact) just touching at gap 0, moving apart at
/// relative speed v0 in the centre-of-mass frame.
solver::Scene separatingPair(double di, double dj, double v0) {
    solver::Scene scene = twoGrains(di, dj, false, 0.0);
    bond(scene);
    auto& p = scene.particles;
    double const mi = p.mass[0], mj = p.mass[1];
    p.velocity.col(0) << -v0 * mj / (mi + mj), 0, 0;  // i on the left moves left
    p.velocity.col(1) << v0 * mi / (mi + mj), 0, 0;
    return scene;
}

double separationSpeed(ParticleArrays const& p) { return p.velocity(0, 1) - p.velocity(0, 0); }

// ---------------------------------------------------------------------------------------------
// docs/physics.md 4.5.3: equilibrium overlap kappa R / k_n.

template <class Law>
double equilibriumOverlap(Law const& law, double d) {
    solver::Scene scene = twoGrains(d, d, false, 0.0);
    auto& p = scene.particles;
    solver::TimeLoop<Law> loop(law, runControl(dt0), scene);
    for (int n = 0; n < 2000; ++n) loop.advance();  // 2.4e-4 s, > 100 damping times
    EXPECT_EQ(loop.neighbours().bridgeCount(), 1u);
    return -gapOf(p);
}

TEST(LiquidBridge, EquilibriumOverlapIsKappaROverKn) {
    // docs/physics.md 4.5.3: two touching grains in zero gravity relax to h = kappa R / k_n
    // (5.0e-11 m for ss), 1 %; with and without the bridge's viscosity.
    double const expectedSs = kappa * smallDiameter / 2 / kn;
    EXPECT_NEAR(expectedSs, 5.0e-11, 0.05e-11);
    for (double d : {smallDiameter, largeDiameter}) {
        double const expected = kappa * d / 2 / kn;
        double const capillary = equilibriumOverlap(capillaryLaw(), d);
        double const wet = equilibriumOverlap(wetLaw(), d);
        std::printf("[ measured ] d = %.1f mm: equilibrium overlap %.5e m (capillary), %.5e m (wet), kappa R/k_n %.5e m\n",
                    d * 1e3, capillary, wet, expected);
        EXPECT_NEAR(capillary, expected, 0.01 * expected) << d;
        EXPECT_NEAR(wet, expected, 0.01 * expected) << d;
    }
}

// ---------------------------------------------------------------------------------------------
// docs/physics.md 4.5.2: pull-apart energy, viscous force off.

class PullApart : public ::testing::TestWithParam<PairCase> {};

TEST_P(PullApart, FinalSpeedFromTheCapillaryWork) {
    auto const& c = GetParam();
    double const work = capillaryWork(c.di, c.dj);
    double const mEff = effectiveMass(c.di, c.dj, false);
    double const escape = std::sqrt(2.0 * work / mEff);
    // The closed form against docs/physics.md 2.2's table (4 and 3 digits).
    EXPECT_NEAR(work, c.tableWork, 1e-3 * c.tableWork) << c.name;
    EXPECT_NEAR(escape, c.tableEscape, 1e-3) << c.name;

    // Above the escape speed: v_f^2 = v0^2 - 2 W_cap / m_eff within 1 % (docs/physics.md 4.5.2).
    double const v0 = 1.5 * escape;
    solver::Scene scene = separatingPair(c.di, c.dj, v0);
    auto& p = scene.particles;
    solver::TimeLoop<contact::CapillaryContact> loop(capillaryLaw(), runControl(dt0), scene);
    ASSERT_EQ(loop.neighbours().bridgeCount(), 1u) << "a bonded pair";
    int steps = 0;
    while (loop.neighbours().bridgeCount() > 0 && steps < 1000000) {
        loop.advance();
        ++steps;
        ASSERT_GE(gapOf(p), 0.0) << "separating from g = 0 the grains never overlap";
    }
    ASSERT_EQ(loop.neighbours().bridgeCount(), 0u);
    double const vf = separationSpeed(p);
    double const expected = v0 * v0 - 2.0 * work / mEff;
    std::printf("[ measured ] %s pull-apart at v0 = %.4f m/s: v_f^2 = %.6e, v0^2 - 2 W/m_eff = %.6e, relative error "
                "%+.2e, rupture after %d steps\n",
                c.name, v0, vf * vf, expected, vf * vf / expected - 1.0, steps);
    EXPECT_NEAR(vf * vf, expected, 0.01 * expected) << c.name;

    // Below the escape speed the pair stays bonded; it turns back at W(g*) = m_eff v0^2 / 2,
    // g* = -lambda ln(1 - m_eff v0^2 / (2 kappa R lambda)) (from the same eq. 3).
    double const slow = 0.9 * escape;
    solver::Scene bonded = separatingPair(c.di, c.dj, slow);
    auto& q = bonded.particles;
    solver::TimeLoop<contact::CapillaryContact> held(capillaryLaw(), runControl(dt0), bonded);
    double widest = 0.0;
    for (int n = 0; n < 30000; ++n) {  // 3.6 ms: out, back, a collision, out again
        held.advance();
        widest = std::max(widest, gapOf(q));
        ASSERT_EQ(held.neighbours().bridgeCount(), 1u) << c.name << " broke at step " << n;
    }
    double const lambda = capillaryPart().decayLength(c.di / 2, c.dj / 2);
    double const turning = -lambda * std::log(1.0 - mEff * slow * slow / (2.0 * kappa * std::sqrt(c.di * c.dj / 4) * lambda));
    std::printf("[ measured ] %s at 0.9 x escape speed: widest gap %.5e m, predicted %.5e m, d_rupt %.5e m\n", c.name,
                widest, turning, capillaryPart().ruptureDistance);
    EXPECT_NEAR(widest, turning, 0.01 * turning) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Table22, PullApart, ::testing::ValuesIn(pairCases),
                         [](auto const& test) { return std::string(test.param.name); });

// ---------------------------------------------------------------------------------------------
// docs/physics.md 4.6.2: viscous separation with f_c off (kappa = 0), v(g) = v0 - C ln(1 + g/delta_0)/m_eff,
// C = (3/2) pi R^2 eta.

struct ViscousRun {
    double worstVelocityError;  ///< max |v - v(g)| / v(g) over the steps while bridged
    double worstErrorOverV0;    ///< max |v - v(g)| / v0 over the steps while bridged
    double finalGap;            ///< [m]
    double finalSpeed;          ///< [m/s]
    bool escaped;
};

ViscousRun viscousSeparation(double di, double dj, double v0, int maxSteps, double dt = dt0,
                             integrate::DampingVelocity damping = integrate::DampingVelocity::predicted) {
    double const mEff = effectiveMass(di, dj, false);
    double const strength = 1.5 * std::numbers::pi * (di / 2) * (dj / 2) * eta;  // C [N s]
    solver::Scene scene = separatingPair(di, dj, v0);
    auto& p = scene.particles;
    solver::TimeLoop<contact::WetContact> loop(wetLaw(0.0), runControl(dt, damping), scene);
    ViscousRun r{};
    for (int n = 0; n < maxSteps; ++n) {
        loop.advance();
        if (loop.neighbours().bridgeCount() == 0) {
            r.escaped = true;
            break;
        }
        double const gap = gapOf(p);
        double const expected = v0 - strength * std::log1p(gap / roughness) / mEff;
        double const error = std::abs(separationSpeed(p) - expected);
        r.worstErrorOverV0 = std::max(r.worstErrorOverV0, error / v0);
        if (expected > 0.0) r.worstVelocityError = std::max(r.worstVelocityError, error / expected);
    }
    r.finalGap = gapOf(p);
    r.finalSpeed = separationSpeed(p);
    return r;
}

TEST(ViscousSeparation, VelocityFollowsTheLogLaw) {
    // docs/physics.md 4.6.2: 0.5 % at dt. Escape needs v0 > J_v/m_eff = 2.00 m/s (ss), 1.00 m/s (ll)
    // (docs/physics.md 2.4 table, delta_0 = 1e-3 <d>).
    double const dRupt = capillaryPart().ruptureDistance;
    for (auto const& c : {pairCases[0], pairCases[2]}) {
        double const mEff = effectiveMass(c.di, c.dj, false);
        double const strength = 1.5 * std::numbers::pi * (c.di / 2) * (c.dj / 2) * eta;
        double const capacity = strength * std::log1p(dRupt / roughness) / mEff;  // J_v / m_eff
        EXPECT_NEAR(capacity, c.di == smallDiameter ? 2.00 : 1.00, 0.005) << c.name;
        double const v0 = 1.5 * capacity;
        auto const r = viscousSeparation(c.di, c.dj, v0, 100000);
        double const expectedFinal = v0 - capacity;
        std::printf("[ measured ] %s viscous separation at v0 = %.4f m/s: worst |v - v(g)|/v(g) %.2e, speed after "
                    "rupture %.5f m/s (log law at d_rupt %.5f)\n",
                    c.name, v0, r.worstVelocityError, r.finalSpeed, expectedFinal);
        EXPECT_TRUE(r.escaped) << c.name;
        EXPECT_LE(r.worstVelocityError, 0.005) << c.name;
        EXPECT_NEAR(r.finalSpeed, expectedFinal, 0.005 * expectedFinal) << c.name;
    }
}

TEST(ViscousSeparation, SlowPairStopsAtTheLogLawGap) {
    // docs/physics.md 4.6.2: below the escape speed the pair stops at g* = delta_0 [exp(m_eff v0 / C) - 1].
    for (auto const& c : {pairCases[0], pairCases[2]}) {
        double const mEff = effectiveMass(c.di, c.dj, false);
        double const strength = 1.5 * std::numbers::pi * (c.di / 2) * (c.dj / 2) * eta;
        double const v0 = 0.5 * (c.di == smallDiameter ? 2.00 : 1.00);
        double const stop = roughness * std::expm1(mEff * v0 / strength);
        auto const r = viscousSeparation(c.di, c.dj, v0, 20000);
        std::printf("[ measured ] %s viscous stop from v0 = %.3f m/s: gap %.5e m, g* %.5e m, relative error %+.2e, "
                    "speed left %.1e m/s, worst |v - v(g)|/v0 %.2e\n",
                    c.name, v0, r.finalGap, stop, r.finalGap / stop - 1.0, r.finalSpeed, r.worstErrorOverV0);
        EXPECT_FALSE(r.escaped) << c.name;
        EXPECT_LE(r.worstErrorOverV0, 0.005) << c.name;
        EXPECT_NEAR(r.finalGap, stop, 0.005 * stop) << c.name;
        EXPECT_LT(r.finalSpeed, 1e-3 * v0) << c.name;
    }
}

TEST(ViscousSeparation, SecondOrderWithThePredictedVelocityFirstWithTheLagged) {
    // docs/physics.md 4.6.2 and 6.3: the bridge force is smooth inside the bridge range, so the error of
    // v(g) is second order with the velocity predictor and first order with the lagged velocity
    // (ss pair escaping at 1.5 x 2.00 m/s; the worst error over the run, per halving of dt).
    using integrate::DampingVelocity;
    double const v0 = 3.0;
    for (auto damping : {DampingVelocity::predicted, DampingVelocity::lagged}) {
        bool const lagged = damping == DampingVelocity::lagged;
        double previous = 0.0;
        for (int k = 0; k < 3; ++k) {
            double const dt = dt0 / (1 << k);
            auto const r = viscousSeparation(smallDiameter, smallDiameter, v0, 1000000, dt, damping);
            ASSERT_TRUE(r.escaped);
            std::printf("[ measured ] ss viscous separation, %s, dt/%d: worst |v - v(g)|/v0 %.3e%s", lagged ? "lagged" : "predicted",
                        1 << k, r.worstErrorOverV0, k == 0 ? "\n" : "");
            if (k > 0) {
                double const ratio = previous / r.worstErrorOverV0;
                std::printf(", ratio %.2f\n", ratio);
                EXPECT_GT(ratio, lagged ? 1.6 : 3.0);
                EXPECT_LT(ratio, lagged ? 2.6 : 5.3);
            }
            previous = r.worstErrorOverV0;
        }
    }
}

}  // namespace
