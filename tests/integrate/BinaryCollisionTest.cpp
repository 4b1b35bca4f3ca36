// Binary normal collisions of the linear spring-dashpot, clamped at zero, against the analytic
// restitution and contact time of docs/physics.md 4.1, with both damping velocities of the integrator
// (docs/physics.md 6.3), and the undamped collision (docs/physics.md 4.1 "Undamped", 8 item 2).

#include "PairTestSupport.hpp"

#include "dem/contact/CollisionTime.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <vector>

namespace {

using namespace dem;
using namespace dem::test;
using integrate::DampingVelocity;

constexpr double approachSpeed = 0.1;  // [m/s], the 1D test of docs/physics.md 4 (introduction)
constexpr int phases = 40;             // onset phases within a step (docs/physics.md 4 introduction)

struct CollisionResult {
    double restitution;
    double contactTime;  ///< the duration of a nonzero contact force [s]
};

/// Two grains (or one on a fixed grain) approaching head-on along x at relative speed v0, the first
/// contact at a fraction `phase` of a step after 3 steps; no gravity.
template <class Law>
CollisionResult collide(Law const& law, double di, double dj, bool fixedJ, double v0, double dt, double phase,
                        DampingVelocity damping = DampingVelocity::predicted) {
    double const gap0 = v0 * dt * (3.0 + phase);  // touch after 3 + phase steps
    solver::Scene scene = twoGrains(di, dj, fixedJ, gap0);
    auto& p = scene.particles;
    // Centre-of-mass frame for a free pair, so that the first contact comes at 3 + phase steps.
    double const mi = p.mass[0], mj = p.mass[1];
    double const vi = fixedJ ? v0 : v0 * mj / (mi + mj), vj = fixedJ ? 0.0 : -v0 * mi / (mi + mj);
    p.velocity.col(0) << vi, 0, 0;
    p.velocity.col(1) << vj, 0, 0;
    solver::TimeLoop<Law> loop(law, runControl(dt, damping), scene);
    int contactSteps = 0;
    bool started = false;
    for (int n = 0; n < 1000000; ++n) {
        loop.advance();
        bool const touching = p.force.col(0).norm() > 0.0;  // the clamped force acts (no gravity here)
        if (touching) {
            started = true;
            ++contactSteps;
        } else if (started) {
            break;
        }
    }
    double const vAfter = p.velocity(0, 0) - (fixedJ ? 0.0 : p.velocity(0, 1));
    return {-vAfter / v0, contactSteps * dt};
}

struct PhaseStatistics {
    double meanError = 0.0;         ///< mean of e_sim - e over the phases
    double worstError = 0.0;        ///< max |e_sim - e|
    double worstContactTime = 0.0;  ///< max |t_sim - t_c'| [s]
    double meanContactTime = 0.0;   ///< mean of t_sim - t_c' [s]
};

template <class Law>
PhaseStatistics overPhases(Law const& law, double di, double dj, bool fixedJ, double dt, DampingVelocity damping,
                           double restitution, double contactTime) {
    PhaseStatistics s;
    for (int k = 0; k < phases; ++k) {
        double const phase = (k + 0.5) / phases;
        auto const r = collide(law, di, dj, fixedJ, approachSpeed, dt, phase, damping);
        double const error = r.restitution - restitution;
        s.meanError += error / phases;
        s.worstError = std::max(s.worstError, std::abs(error));
        s.worstContactTime = std::max(s.worstContactTime, std::abs(r.contactTime - contactTime));
        s.meanContactTime += (r.contactTime - contactTime) / phases;
    }
    return s;
}

struct PairCase {
    char const* name;
    double di, dj;
    bool fixedJ;
    double tableRestitution;  // e' of docs/physics.md 4.1 table
    double tableContactTime;  // t_c' of docs/physics.md 4.1 table [s]
};

/// gtest and ctest name a case by its pair.
void PrintTo(PairCase const& c, std::ostream* os) { *os << c.name; }

// docs/physics.md 4.1 table, clamped columns e' and t_c'.
PairCase const pairCases[] = {
    {"ss", smallDiameter, smallDiameter, false, 0.3465, 1.477e-6},
    {"sl", smallDiameter, largeDiameter, false, 0.4335, 2.071e-6},
    {"ll", largeDiameter, largeDiameter, false, 0.6504, 4.798e-6},
    {"small on fixed", smallDiameter, largeDiameter, true, 0.4515, 2.217e-6},
    {"large on fixed", largeDiameter, largeDiameter, true, 0.7321, 6.957e-6},
};

class DampedCollision : public ::testing::TestWithParam<PairCase> {};

TEST_P(DampedCollision, RestitutionAndContactTime) {
    auto const& c = GetParam();
    auto const exact = contact::LinearCollision::of(kn, gammaN, effectiveMass(c.di, c.dj, c.fixedJ));
    // The analytic reference against docs/physics.md 4.1's table (4 digits, one unit of the last).
    EXPECT_NEAR(exact.restitutionClamped, c.tableRestitution, 1e-4);
    EXPECT_NEAR(exact.contactTimeClamped, c.tableContactTime, 1e-9);
    auto const law = dryLaw();
    for (auto damping : {DampingVelocity::lagged, DampingVelocity::predicted}) {
        bool const lagged = damping == DampingVelocity::lagged;
        auto const atDt = overPhases(law, c.di, c.dj, c.fixedJ, dt0, damping, exact.restitutionClamped, exact.contactTimeClamped);
        auto const atDt8 = overPhases(law, c.di, c.dj, c.fixedJ, dt0 / 8, damping, exact.restitutionClamped,
                                      exact.contactTimeClamped);
        std::printf("[ measured ] %s %s: e' %.4f; dt: mean bias %+.5f, worst %.5f, t - t_c' mean %+.2f dt, worst %.2f dt; "
                    "dt/8: mean bias %+.6f, worst %.5f, t - t_c' mean %+.2f, worst %.2f (dt/8)\n",
                    c.name, lagged ? "lagged" : "predicted", exact.restitutionClamped, atDt.meanError, atDt.worstError,
                    atDt.meanContactTime / dt0, atDt.worstContactTime / dt0, atDt8.meanError, atDt8.worstError,
                    atDt8.meanContactTime / (dt0 / 8), atDt8.worstContactTime / (dt0 / 8));
        // docs/physics.md 4.1 "Damped" and 8 item 3: single collision within 0.045; phase-mean bias within
        // 0.02 (lagged) or 0.01 (predicted); within 0.004 at dt/8; contact time within +-1 dt.
        EXPECT_LE(atDt.worstError, 0.045) << c.name;
        EXPECT_LE(std::abs(atDt.meanError), lagged ? 0.02 : 0.01) << c.name;
        EXPECT_LE(std::abs(atDt8.meanError), 0.004) << c.name;
        if (!lagged) {
            EXPECT_LE(atDt.worstContactTime, dt0) << c.name;
            EXPECT_LE(atDt8.worstContactTime, dt0 / 8) << c.name;
        } else {
            // The lagged dashpot sees the velocity of half a step earlier, so the force reaches zero
            // early by a fixed fraction of a step (measured: -0.69 dt ss, -0.51 sl, -0.47 on the
            // base): a first-order shift on top of the +-1 dt of sampling. Its mean is within 1 dt,
            // the worst single collision within 1.5 dt.
            EXPECT_LE(std::abs(atDt.meanContactTime), dt0) << c.name;
            EXPECT_LE(atDt.worstContactTime, 1.5 * dt0) << c.name;
            EXPECT_LE(atDt8.worstContactTime, 1.5 * dt0 / 8) << c.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Table41, DampedCollision, ::testing::ValuesIn(pairCases),
                         [](auto const& test) {
                             std::string name = test.param.name;
                             std::replace(name.begin(), name.end(), ' ', '_');
                             return name;
                         });

/// Mean restitution bias over the phases at dt0 / 2^k, k = 0..levels-1 (ss pair).
std::vector<double> biasByHalving(DampingVelocity damping, int levels) {
    auto const exact = contact::LinearCollision::of(kn, gammaN, effectiveMass(smallDiameter, smallDiameter, false));
    std::vector<double> bias;
    double dt = dt0;
    for (int k = 0; k < levels; ++k, dt /= 2) {
        bias.push_back(overPhases(dryLaw(), smallDiameter, smallDiameter, false, dt, damping, exact.restitutionClamped,
                                  exact.contactTimeClamped)
                           .meanError);
    }
    return bias;
}

TEST(DampedCollisionConvergence, PredictedDampingVelocityIsSecondOrder) {
    // docs/physics.md 6.3 and 4.1: with the predicted v_{n+1} the mean bias shrinks about 4x per halving.
    auto const bias = biasByHalving(DampingVelocity::predicted, 4);
    for (std::size_t k = 0; k + 1 < bias.size(); ++k) {
        double const ratio = bias[k] / bias[k + 1];
        std::printf("[ measured ] ss predicted: bias(dt/%d) %+.3e, ratio to the next halving %.2f\n", 1 << k, bias[k], ratio);
        EXPECT_GT(ratio, 3.0);  // order > 1.58
        EXPECT_LT(ratio, 5.3);  // order < 2.4
    }
    std::printf("[ measured ] ss predicted: bias(dt/8) %+.3e\n", bias.back());
}

TEST(DampedCollisionConvergence, LaggedDampingVelocityIsFirstOrder) {
    // docs/physics.md 6.3 and 4.1: with the half-step velocity the mean bias halves per halving.
    auto const bias = biasByHalving(DampingVelocity::lagged, 4);
    for (std::size_t k = 0; k + 1 < bias.size(); ++k) {
        double const ratio = bias[k] / bias[k + 1];
        std::printf("[ measured ] ss lagged: bias(dt/%d) %+.3e, ratio to the next halving %.2f\n", 1 << k, bias[k], ratio);
        EXPECT_GT(ratio, 1.6);  // order > 0.68
        EXPECT_LT(ratio, 2.5);  // order < 1.32
    }
    std::printf("[ measured ] ss lagged: bias(dt/8) %+.3e\n", bias.back());
}

TEST(UndampedCollision, RestitutionIsOneToSecondOrder) {
    // docs/physics.md 4.1 "Undamped" and 8 item 2: |e - 1| <= 5e-3 per collision at dt, phase-mean
    // <= 1e-4, and the worst-phase error of order 2 (here: a fit over dt .. dt/16 between 1.6 and 2.6).
    auto const law = dryLaw(0.0);
    double const tc = contact::LinearCollision::of(kn, 0.0, effectiveMass(smallDiameter, smallDiameter, false))
                          .contactTimeClamped;
    std::vector<double> logDt, logWorst;
    double dt = dt0;
    for (int k = 0; k < 5; ++k, dt /= 2) {
        auto const s = overPhases(law, smallDiameter, smallDiameter, false, dt, DampingVelocity::predicted, 1.0, tc);
        std::printf("[ measured ] ss undamped dt/%d: worst |e - 1| %.3e, phase-mean e - 1 %+.3e\n", 1 << k, s.worstError,
                    s.meanError);
        if (k == 0) {
            EXPECT_LE(s.worstError, 5e-3);
            EXPECT_LE(std::abs(s.meanError), 1e-4);
            EXPECT_LE(s.worstContactTime, dt0);
        }
        logDt.push_back(std::log(dt));
        logWorst.push_back(std::log(s.worstError));
    }
    // Least-squares slope of log(worst error) against log(dt) (docs/physics.md 6b protocol).
    double const n = static_cast<double>(logDt.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < logDt.size(); ++k) {
        sx += logDt[k];
        sy += logWorst[k];
        sxx += logDt[k] * logDt[k];
        sxy += logDt[k] * logWorst[k];
    }
    double const order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    std::printf("[ measured ] ss undamped: observed order of the worst-phase error %.2f\n", order);
    EXPECT_GT(order, 1.6);
    EXPECT_LT(order, 2.6);
}

}  // namespace
