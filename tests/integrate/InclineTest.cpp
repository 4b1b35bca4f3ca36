// A sphere on an inclined flat frictional wall (docs/physics.md 4.3 and 8 items 6-7). The "wall" is a
// fixed grain of radius 1 m under the 0.8 mm sphere, and the incline is made by tilting gravity
// (boundary::Gravity::inclined): the incline normal is then z, and over the few tenths of a
// millimetre the sphere travels here the big grain's surface departs from its tangent plane by
// x^2/(2 R) < 1e-7 m and its normal turns by x/R < 5e-4 rad, a relative change of the downhill
// gravity of at most 5e-4 / tan(20 deg) = 1.4e-3 at the end of the run and a third of that in
// the mean, inside the 0.5 % tolerance.

#include "PairTestSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace dem;
using namespace dem::test;

constexpr double g = 9.81;            // [m/s^2]
constexpr double wallRadius = 1.0;    // [m]

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

/// The 0.8 mm sphere on the 1 m grain, gravity tilted by alpha. With `locked`, its rotation is
/// locked (1/I = 0, so w stays 0).
solver::Scene sphereOnIncline(double alphaDegrees, bool locked) {
    solver::Scene scene = sphereOnWall(alphaDegrees, wallRadius);
    if (locked) scene.particles.invInertia[0] = 0.0;
    return scene;
}

struct Run {
    double acceleration;   ///< downhill (x) acceleration between t1 and t2 [m/s^2]
    double drift;          ///< |x(t2) - x(t1)| [m]
    double worstCapRatio;  ///< max |f_t| / (mu f_contact) after t1
    double spring;         ///< |tangential spring| at the end [m]
    double speedChange;    ///< |dv| between t1 and t2 [m/s]
};

Run slide(double alphaDegrees, bool locked, double t1, double t2) {
    solver::Scene scene = sphereOnIncline(alphaDegrees, locked);
    auto& p = scene.particles;
    solver::TimeLoop<contact::DryContact> loop(dryLaw(), runControl(dt0), scene);
    auto const n1 = static_cast<long>(std::lround(t1 / dt0)), n2 = static_cast<long>(std::lround(t2 / dt0));
    Run r{};
    auto const [v1, x1] = advanceSampling(loop, p, n1, n2, [&](pairloop::PairForceRecord const& record) {
        EXPECT_GT(record.normalForce[0], 0.0) << "the sphere must stay in contact";
        r.worstCapRatio = std::max(r.worstCapRatio, record.tangentialForce[0].norm() / (mu * record.normalForce[0]));
    });
    r.acceleration = (p.velocity(0, 0) - v1) / (static_cast<double>(n2 - n1) * dt0);
    r.speedChange = std::abs(p.velocity(0, 0) - v1);
    r.drift = std::abs(p.position(0, 0) - x1);
    r.spring = loop.neighbours().states()[0].tangentialSpring.norm();
    return r;
}

TEST(Incline, FreeSphereRollsAtFiveSeventhsGSinAlpha) {
    // docs/physics.md 4.3a: for alpha < 54.46 deg it rolls without slip at a = (5/7) g sin(alpha):
    // 2.397 m/s^2 at 20 deg, 2.961 at 25 deg; 0.5 % after the initial contact transient.
    for (double alpha : {20.0, 25.0}) {
        double const expected = 5.0 / 7.0 * g * std::sin(radians(alpha));
        auto const r = slide(alpha, false, 1e-3, 8e-3);
        std::printf("[ measured ] rolling at %.0f deg: a = %.5f m/s^2, (5/7) g sin = %.5f, relative error %+.2e, "
                    "|f_t|/(mu f_c) <= %.3f\n",
                    alpha, r.acceleration, expected, r.acceleration / expected - 1.0, r.worstCapRatio);
        EXPECT_NEAR(r.acceleration, expected, 0.005 * expected) << alpha;
        EXPECT_LT(r.worstCapRatio, 1.0) << "rolling without slip stays below the cap, " << alpha;
    }
    EXPECT_NEAR(5.0 / 7.0 * g * std::sin(radians(20.0)), 2.397, 0.001);  // docs/physics.md 4.3a
    EXPECT_NEAR(5.0 / 7.0 * g * std::sin(radians(25.0)), 2.961, 0.001);
}

TEST(Incline, LockedSphereRestsBelowTheFrictionAngle) {
    // docs/physics.md 4.3b: at rest for tan(alpha) < mu (alpha < 21.80 deg); drift < 1e-9 m in 1 s at
    // 20 deg. This run lasts 0.05 s (after a 1 ms transient), so the bound scaled to its length is
    // 0.05 x 1e-9 m = 5e-11 m. The static spring is m g sin(alpha)/k_t = 2.9e-12 m and stays
    // below the cap mu f_contact / k_t.
    double const t1 = 1e-3, t2 = 51e-3;
    auto const r = slide(20.0, true, t1, t2);
    double const staticSpring = grainMass(smallDiameter) * g * std::sin(radians(20.0)) / kt;
    std::printf("[ measured ] locked at 20 deg: drift %.2e m over %.2f s, speed change %.2e m/s, spring %.4e m "
                "(m g sin/k_t %.4e), |f_t|/(mu f_c) <= %.4f\n",
                r.drift, t2 - t1, r.speedChange, r.spring, staticSpring, r.worstCapRatio);
    EXPECT_LT(r.drift, 1e-9 * (t2 - t1) / 1.0);
    EXPECT_NEAR(staticSpring, 2.9e-12, 0.05e-12);  // docs/physics.md 4.3b
    EXPECT_NEAR(r.spring, staticSpring, 0.01 * staticSpring);
    EXPECT_LT(r.worstCapRatio, 1.0);
}

TEST(Incline, LockedSphereSlidesAboveTheFrictionAngle) {
    // docs/physics.md 4.3b: a = g (sin(alpha) - mu cos(alpha)) = 0.5895 m/s^2 at 25 deg, 0.5 %.
    double const expected = g * (std::sin(radians(25.0)) - mu * std::cos(radians(25.0)));
    EXPECT_NEAR(expected, 0.5895, 0.0001);
    auto const r = slide(25.0, true, 1e-3, 8e-3);
    std::printf("[ measured ] locked at 25 deg: a = %.5f m/s^2, g (sin - mu cos) = %.5f, relative error %+.2e\n",
                r.acceleration, expected, r.acceleration / expected - 1.0);
    EXPECT_NEAR(r.acceleration, expected, 0.005 * expected);
    EXPECT_NEAR(r.worstCapRatio, 1.0, 1e-9);  // it slides: the friction force sits on the cap
}

}  // namespace
