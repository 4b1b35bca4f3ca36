// The rolling resistance `rollingModel epsd2` (docs/physics.md 3.4) integrated in time against
// analytic results. A 0.8 mm sphere rests on a flat frictional wall (a fixed grain of radius 1 m
// under it, the incline made by tilting gravity, as in InclineTest.cpp) with the rolling friction
// mu_r. The cap on the rolling torque, mu_r R* f_contact, holds the sphere while
//   m g sin(alpha) a <= mu_r R* m g cos(alpha),  i.e.  tan(alpha) <= mu_r R* / a,
// (a = R - h/2 the friction force's lever arm, R* = R R_wall / (R + R_wall)); above that angle
// it rolls without slip under the full mobilisation torque, and its centre accelerates at
//   g (sin(alpha) - mu_r (R* / a) cos(alpha)) / (1 + I / (m a^2)) = (5/7) g (sin - mu_r R*/a cos),
// from m v' = m g sin - F and I v'/a = F a - mu_r R* m g cos (docs/physics.md 4.3d). The torque
// never exceeds the cap, and sits on it while the sphere rolls.

#include "PairTestSupport.hpp"

#include "dem/contact/rolling/ElasticPlasticRolling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace dem;
using namespace dem::test;

using RollingDry = contact::ContactLaw<contact::LinearSpringDashpot, contact::CoulombSpringDashpot, contact::NoCohesion,
                                       contact::NoViscous, contact::ElasticPlasticRolling>;

constexpr double g = 9.81;          // [m/s^2]
constexpr double wallRadius = 1.0;  // [m]
constexpr double rollingFriction = 0.1;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

RollingDry rollingLaw(double friction = rollingFriction) {
    RollingDry law{};
    law.normal = {kn, gammaN};
    law.tangential = {kt, gammaT, mu};
    law.rolling = {friction};
    return law;
}

/// mu_r R* / R of the 0.8 mm sphere on the wall: the tangent of the angle it starts to roll at
/// (the arm a = R - h/2 is R within 1e-8 here: h = m g / k_n < 7e-12 m).
double thresholdTangent() {
    double const r = smallDiameter / 2;
    return rollingFriction * contact::reducedRadius(r, wallRadius) / r;
}

struct Run {
    double acceleration;   ///< downhill (x) acceleration between t1 and t2 [m/s^2]
    double drift;          ///< |x(t2) - x(t1)| [m]
    double spin;           ///< |w(t2)| [rad/s]
    double worstCapRatio;  ///< max |M| / (mu_r R* f_contact) after t1
    double leastCapRatio;  ///< min of the same after t1
    double slipRatio;      ///< max |f_t| / (mu f_contact) after t1
};

/// The sphere at rest on the wall's top, gravity tilted by alpha, for t2 seconds.
Run roll(double alphaDegrees, double t1, double t2) {
    solver::Scene scene = sphereOnWall(alphaDegrees, wallRadius);
    auto& p = scene.particles;
    RollingDry const law = rollingLaw();
    solver::TimeLoop<RollingDry> loop(law, runControl(dt0), scene);
    auto const n1 = static_cast<long>(std::lround(t1 / dt0)), n2 = static_cast<long>(std::lround(t2 / dt0));
    double const reduced = contact::reducedRadius(p.radius[0], p.radius[1]);
    Run r{};
    r.leastCapRatio = 1e300;
    auto const [v1, x1] = advanceSampling(loop, p, n1, n2, [&](pairloop::PairForceRecord const& record) {
        double const contactForce = record.normalForce[0];  // dry: the normal force is f_contact
        EXPECT_GT(contactForce, 0.0) << "the sphere must stay in contact";
        double const torque = loop.neighbours().rollingTorques()[0].norm();
        double const cap = rollingFriction * reduced * contactForce;
        r.worstCapRatio = std::max(r.worstCapRatio, torque / cap);
        r.leastCapRatio = std::min(r.leastCapRatio, torque / cap);
        r.slipRatio = std::max(r.slipRatio, record.tangentialForce[0].norm() / (mu * contactForce));
    });
    r.acceleration = (p.velocity(0, 0) - v1) / (static_cast<double>(n2 - n1) * dt0);
    r.drift = std::abs(p.position(0, 0) - x1);
    r.spin = p.angularVelocity.col(0).norm();
    return r;
}

TEST(RollingResistance, ThresholdAngleIsTheRollingFriction) {
    // mu_r R*/R = 0.1 x 1 / (1 + 4e-4): 5.71 degrees.
    EXPECT_NEAR(std::atan(thresholdTangent()) * 180.0 / std::numbers::pi, 5.7085, 1e-3);
}

TEST(RollingResistance, SphereStaysBelowItsRollingThreshold) {
    // At 0.8 of the threshold's tangent: after the start's transient (gravity switched on at
    // once rocks the undamped rolling spring) the sphere rocks in place: it travels less than
    // 1e-9 m in 10 ms, where rolling freely it would go (5/7) g sin(alpha) t^2 / 2 = 1e-4 m. The
    // torque stays below the cap.
    double const alpha = std::atan(0.8 * thresholdTangent()) * 180.0 / std::numbers::pi;
    auto const r = roll(alpha, 2e-3, 12e-3);
    std::printf("[ measured ] at %.3f deg (0.8 of the threshold's tangent): drift %.2e m in 10 ms, |w| %.2e rad/s, "
                "|M| / cap %.4f to %.4f, |f_t| / (mu f_c) <= %.3f\n",
                alpha, r.drift, r.spin, r.leastCapRatio, r.worstCapRatio, r.slipRatio);
    EXPECT_LT(r.drift, 1e-9);
    EXPECT_LT(r.worstCapRatio, 1.0);
    EXPECT_LT(r.slipRatio, 1.0);
}

TEST(RollingResistance, SphereRollsAboveItsThresholdAtTheReducedAcceleration) {
    // At 10 and 15 degrees (tan 1.76 and 2.68 times the threshold's; below the friction angle,
    // tan = mu = 0.4, so it rolls without slip): the acceleration of the header, 0.5 %, with the
    // torque on its cap throughout.
    for (double const alpha : {10.0, 15.0}) {
        double const s = std::sin(radians(alpha)), c = std::cos(radians(alpha));
        double const expected = 5.0 / 7.0 * g * (s - thresholdTangent() * c);
        auto const r = roll(alpha, 1e-3, 8e-3);
        std::printf("[ measured ] rolling at %.0f deg: a = %.5f m/s^2, (5/7) g (sin - mu_r R*/R cos) = %.5f, relative error "
                    "%+.2e, |M| / cap %.12f to %.12f, |f_t| / (mu f_c) <= %.3f\n",
                    alpha, r.acceleration, expected, r.acceleration / expected - 1.0, r.leastCapRatio, r.worstCapRatio,
                    r.slipRatio);
        EXPECT_NEAR(r.acceleration, expected, 0.005 * expected) << alpha;
        // Free of rolling resistance it would be (5/7) g sin(alpha), 12 % (15 deg) to 26 % (10 deg) more.
        EXPECT_GT(5.0 / 7.0 * g * s, 1.1 * r.acceleration);
        EXPECT_LE(r.worstCapRatio, 1.0 + 1e-12) << "the torque never exceeds mu_r R* f_contact";
        EXPECT_GT(r.leastCapRatio, 1.0 - 1e-9) << "rolling, the torque sits on its cap";
        EXPECT_LT(r.slipRatio, 1.0) << "it rolls without slip";
    }
}

TEST(RollingResistance, OnePairTorqueIsThePureCoupleOfTheSpringUpToTheCap) {
    // One pair in contact (a 0.8 mm grain pressed on an equal one by h = 1e-6 m), grain i turning
    // at w about y relative to j, for steps of dt: the torque on i is -k_r w dt per step with
    // k_r = k_t R*^2 (R* = R/2) until |M| reaches mu_r R* f_contact, then stays there; grain j
    // gets -M, so the pair adds no angular momentum; the force is the law without rolling's.
    RollingDry const law = rollingLaw();
    contact::DryContact const plain = dryLaw();
    double const r = smallDiameter / 2, h = 1e-6, dt = 1e-7, w = 50.0;
    contact::PairGeometry const geometry{Eigen::Vector3d::UnitX(), -h, r, r};
    contact::PairKinematics const kinematics{0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, w, 0.0)};
    contact::PairState state, plainState;
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
    double const stiffness = kt * (r / 2) * (r / 2);
    double const cap = rollingFriction * (r / 2) * kn * h;
    int onCap = 0;
    for (int step = 1; step <= 400; ++step) {
        contact::PairForce const f = law(geometry, kinematics, state, torque, dt);
        contact::PairForce const g0 = plain(geometry, kinematics, plainState, dt);
        ASSERT_EQ(f.normal, g0.normal);
        ASSERT_EQ(f.tangential, g0.tangential);
        ASSERT_EQ(f.rollingTorque, torque) << "the torque on i is the pair's rolling history";
        double const elastic = stiffness * w * dt * step;
        if (elastic < cap) {
            EXPECT_NEAR(torque.y(), -elastic, 1e-12 * elastic) << step;
        } else {
            EXPECT_NEAR(torque.y(), -cap, 1e-12 * cap) << step;
            ++onCap;
        }
        EXPECT_EQ(torque.x(), 0.0);
        EXPECT_EQ(torque.z(), 0.0);
    }
    EXPECT_GT(onCap, 100);
    // Twisting about the normal is not resisted, and a pair apart forgets its torque.
    contact::PairKinematics const twist{0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(w, 0.0, 0.0)};
    contact::PairState twisted;
    Eigen::Vector3d none = Eigen::Vector3d::Zero();
    for (int step = 0; step < 10; ++step) EXPECT_EQ(law(geometry, twist, twisted, none, dt).rollingTorque.norm(), 0.0);
    contact::PairGeometry const apart{Eigen::Vector3d::UnitX(), 1e-6, r, r};
    law(apart, kinematics, state, torque, dt);
    EXPECT_EQ(torque.norm(), 0.0);
}

}  // namespace
