// The Hertz-Mindlin law (docs/physics.md 3.2) integrated in time against analytic results: the
// contact time of an undamped head-on collision, 2.868 (m*^2 / (R* E*^2 v0))^(1/5) (Johnson,
// Contact Mechanics, 1985, 11.2); the restitution coefficient equal to `restitution` at impact
// speeds two decades apart (the damping's form makes e independent of the speed, and its
// coefficient is solved for e); Mindlin's tangential stiffness 8 G* sqrt(R* h) at two overlaps;
// and an oblique impact in gross sliding, where the tangential impulse is mu times the normal one
// whatever the tangential law (Maw, Barber and Fawcett, Wear 38, 1976: the sliding regime).

#include "PairTestSupport.hpp"

#include "dem/contact/Laws.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace dem;
using namespace dem::test;

constexpr double youngModulus = 1e8, poissonRatio = 0.3;  // a soft grain: 150-350 steps per contact at dt 1e-7 s
constexpr double dt = 1e-7;

contact::HertzMindlinContact hertzMindlin(double restitution, double friction = mu) {
    return contact::hertzMindlinLaw(youngModulus, poissonRatio, restitution, friction, rho);
}

struct Impact {
    double restitution;    ///< -v_n after / v_n before
    double contactTime;    ///< duration of a nonzero normal force [s]
    double normalChange;   ///< change of grain i's normal velocity [m/s]
    double tangentialChange;  ///< change of grain i's tangential velocity [m/s]
};

/// Grain i (diameter d) hits grain j of the same size (or of diameter dj) along x at normal speed vn (relative),
/// with tangential speed vt along y (relative) and no spin; j fixed or free (then both move, in
/// their centre-of-mass frame). The changes are grain i's.
Impact impact(contact::HertzMindlinContact const& law, double d, double vn, double vt, bool fixedJ = false, double dj = 0.0) {
    double const gap0 = vn * dt * 3.5;
    solver::Scene scene = twoGrains(d, dj > 0.0 ? dj : d, fixedJ, 0.0);
    auto& p = scene.particles;
    // i on the +x side of j, moving towards it.
    p.position.col(0) << (p.radius[0] + p.radius[1]) + gap0, 0, 0;
    p.position.col(1).setZero();
    double const share = fixedJ ? 1.0 : 0.5;  // equal masses: each moves half the relative speed
    p.velocity.col(0) << -share * vn, share * vt, 0;
    if (!fixedJ) p.velocity.col(1) << share * vn, -share * vt, 0;
    auto control = runControl(dt);
    control.maxEnergyGain = 0.0;  // the energy check measures against gravity, which this scene has none of
    solver::TimeLoop<contact::HertzMindlinContact> loop(law, control, scene);
    Eigen::Vector3d const v0 = p.velocity.col(0);
    int steps = 0;
    bool started = false;
    for (int n = 0; n < 10000000; ++n) {
        loop.advance();
        bool const touching = -gapOf(p) > 0.0;
        if (touching) {
            started = true;
            ++steps;
        } else if (started) {
            break;
        }
    }
    double const normalAfter = p.velocity(0, 0) - (fixedJ ? 0.0 : p.velocity(0, 1));
    return {normalAfter / vn, steps * dt, p.velocity(0, 0) - v0.x(), p.velocity(1, 0) - v0.y()};
}

double effectiveModulus() { return youngModulus / (2.0 * (1.0 - poissonRatio * poissonRatio)); }

TEST(HertzCollision, UndampedContactTimeFollowsTheHertzLaw) {
    // Two free grains of one size: m* = m / 2, R* = R / 2.
    for (double const v0 : {0.05, 0.5, 2.0}) {
        double const d = smallDiameter, m = 0.5 * grainMass(d), reduced = d / 4.0, e = effectiveModulus();
        double const expected = 2.868 * std::pow(m * m / (reduced * e * e * v0), 0.2);
        Impact const r = impact(hertzMindlin(1.0, 0.0), d, v0, 0.0);
        std::printf("[ measured ] v0 = %.2f m/s: t_c = %.5e s, Hertz %.5e s (%.3f %%), e = %.6f\n", v0, r.contactTime, expected,
                    100.0 * (r.contactTime / expected - 1.0), r.restitution);
        EXPECT_NEAR(r.contactTime / expected, 1.0, 5e-3) << "v0 " << v0;
        EXPECT_NEAR(r.restitution, 1.0, 1e-4) << "an undamped Hertz contact returns the impact's energy";
    }
}

TEST(HertzCollision, RestitutionIsTheGivenOneAtEverySpeed) {
    for (double const e : {0.3, 0.6, 0.9}) {
        for (double const v0 : {0.02, 0.2, 2.0}) {
            Impact const r = impact(hertzMindlin(e, 0.0), smallDiameter, v0, 0.0);
            std::printf("[ measured ] restitution %.2f, v0 = %.2f m/s: e = %.5f\n", e, v0, r.restitution);
            EXPECT_NEAR(r.restitution, e, 2e-3) << "restitution " << e << " at v0 " << v0;
        }
    }
}

TEST(HertzCollision, AgainstAFixedGrainTheDampingIsThatOfTheGrainPair) {
    // m* comes from both grains' radii (as LIGGGHTS takes both masses), half the moving grain's
    // mass against a fixed grain: the rebound is then that of the damping ratio zeta / sqrt(2).
    for (double const e : {0.3, 0.7}) {
        double const zeta = contact::HertzSpringDashpot::dampingRatioFor(e);
        double const expected = contact::HertzSpringDashpot::restitutionFor(zeta / std::sqrt(2.0));
        for (double const v0 : {0.05, 1.0}) {
            Impact const r = impact(hertzMindlin(e, 0.0), smallDiameter, v0, 0.0, true);
            std::printf("[ measured ] on a fixed grain, restitution %.2f, v0 = %.2f m/s: e = %.5f (zeta/sqrt 2: %.5f)\n", e, v0,
                        r.restitution, expected);
            EXPECT_NEAR(r.restitution, expected, 2e-3);
        }
    }
}

TEST(HertzCollision, DampingRatioReproducesTheRestitutionItWasSolvedFor) {
    // The one-dimensional solve against its own inverse, and against the undamped limit.
    EXPECT_EQ(contact::HertzSpringDashpot::dampingRatioFor(1.0), 0.0);
    EXPECT_NEAR(contact::HertzSpringDashpot::restitutionFor(0.0), 1.0, 1e-6);
    for (double const e : {0.1, 0.5, 0.95}) {
        double const zeta = contact::HertzSpringDashpot::dampingRatioFor(e);
        EXPECT_GT(zeta, 0.0);
        EXPECT_NEAR(contact::HertzSpringDashpot::restitutionFor(zeta), e, 1e-9);
    }
}

TEST(MindlinSpring, StiffnessGrowsAsTheSquareRootOfTheOverlap) {
    // One step of a held contact at overlap h, sheared at speed v for dt from an unstretched
    // spring, no damping: f_t = -k_t v dt, k_t = 8 G* sqrt(R* h).
    auto const law = hertzMindlin(1.0, 10.0);  // no damping (e = 1), friction never reached
    double const r = 0.5 * smallDiameter, shear = 1e-3, step = 1e-7;
    double const g = youngModulus / (4.0 * (2.0 - poissonRatio) * (1.0 + poissonRatio));
    for (double const h : {1e-6, 4e-6}) {
        contact::PairGeometry const geometry{Eigen::Vector3d::UnitX(), -h, r, r};
        contact::PairKinematics const kinematics{0.0, Eigen::Vector3d(0.0, shear, 0.0)};
        contact::PairState state;
        contact::PairForce const f = law(geometry, kinematics, state, step);
        double const expected = -8.0 * g * std::sqrt(0.5 * r * h) * shear * step;
        EXPECT_NEAR(f.tangential.y() / expected, 1.0, 1e-12) << "overlap " << h;
        EXPECT_EQ(f.tangential.x(), 0.0);
        // The spring kept: the elastic force over 8 G* sqrt(R*), sqrt(h) v dt.
        EXPECT_NEAR(state.tangentialSpring.y() / (std::sqrt(h) * shear * step), 1.0, 1e-12);
    }
}

TEST(MindlinSpring, DampingIsTheNormalPartsAtTheTangentialStiffness) {
    // gamma_t = 2 zeta sqrt(8 G* sqrt(R*) m* / 6) h^(1/4): at a spring of zero length, f_t = -gamma_t v.
    auto const law = hertzMindlin(0.5, 10.0);
    double const r = 0.5 * smallDiameter, h = 2e-6, shear = 1e-2;
    contact::PairGeometry const geometry{Eigen::Vector3d::UnitX(), -h, r, r};
    contact::PairKinematics const kinematics{0.0, Eigen::Vector3d(0.0, 0.0, shear)};
    contact::PairState state;
    contact::PairForce const f = law(geometry, kinematics, state, 0.0);  // dt 0: the spring stays 0
    double const g = youngModulus / (4.0 * (2.0 - poissonRatio) * (1.0 + poissonRatio));
    double const reduced = 0.5 * r, mass = 0.5 * grainMass(smallDiameter);
    double const zeta = contact::HertzSpringDashpot::dampingRatioFor(0.5);
    double const gamma = 2.0 * zeta * std::sqrt(8.0 * g * std::sqrt(reduced) * mass / 6.0) * std::pow(h, 0.25);
    EXPECT_NEAR(f.tangential.z() / (-gamma * shear), 1.0, 1e-12);
}

TEST(MindlinSpring, ObliqueImpactInGrossSlidingTakesMuOfTheNormalImpulse) {
    // A grain on a fixed grain a hundred times larger (nearly a flat wall: the normal turns by
    // 1e-3 rad while they touch), its tangential speed above what the contact can stop (the
    // contact point's speed changes by (1 + 1/k^2) mu (1 + e) v_n = 0.36 m/s of 0.6): it slides
    // throughout, so its tangential impulse is mu times the normal one.
    double const friction = 0.3;
    auto const law = hertzMindlin(0.7, friction);
    Impact const r = impact(law, smallDiameter, 0.2, 0.6, true, 100.0 * smallDiameter);
    std::printf("[ measured ] gross sliding: dv_t / (mu dv_n) = %.6f, e = %.5f\n", -r.tangentialChange / (friction * r.normalChange),
                r.restitution);
    EXPECT_NEAR(-r.tangentialChange / (friction * r.normalChange), 1.0, 3e-3);
    EXPECT_NEAR(r.restitution, 0.7, 5e-3);  // m* is nearly the grain's own mass against so large a grain
}

}  // namespace
