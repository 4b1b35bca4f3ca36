// Oblique collisions with friction: conservation of linear and angular momentum (docs/physics.md 4.1
// "Momentum conservation" and 8 item 4) and the gross-sliding impulse ratio with the Coulomb cap
// at every step (docs/physics.md 4.2 and 8 item 5).

#include "PairTestSupport.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

namespace {

using namespace dem;
using namespace dem::test;
using Eigen::Vector3d;

struct Momenta {
    Vector3d linear;
    Vector3d angular;      ///< about the origin, orbital plus spin I w
    double linearScale;    ///< sum of m |v|
    double angularScale;   ///< sum of m |r x v| + I |w|
};

Momenta momenta(ParticleArrays const& p) {
    Momenta m{Vector3d::Zero(), Vector3d::Zero(), 0.0, 0.0};
    for (Index i = 0; i < p.size(); ++i) {
        Vector3d const v = p.velocity.col(i), r = p.position.col(i), w = p.angularVelocity.col(i);
        double const inertia = 0.4 * p.mass[i] * p.radius[i] * p.radius[i];
        m.linear += p.mass[i] * v;
        Vector3d const orbital = p.mass[i] * r.cross(v);
        m.angular += orbital + inertia * w;
        m.linearScale += p.mass[i] * v.norm();
        m.angularScale += orbital.norm() + inertia * w.norm();
    }
    return m;
}

/// A small and a large grain meeting obliquely off the origin, both spinning, with a common drift.
solver::Scene obliqueScene() {
    solver::Scene scene = twoGrains(smallDiameter, largeDiameter, false, 0.0);
    auto& p = scene.particles;
    Vector3d const normal = Vector3d(0.8, -0.3, 0.5).normalized();  // from i towards j
    Vector3d const tangent = normal.cross(Vector3d::UnitZ()).normalized();
    double const approach = 0.1, slip = 0.15;                      // [m/s]
    double const gap0 = approach * dt0 * 3.4;
    Vector3d const ri(1.1e-3, -2.3e-3, 0.7e-3);
    p.position.col(0) = ri;
    p.position.col(1) = ri + (p.radius[0] + p.radius[1] + gap0) * normal;
    double const mi = p.mass[0], mj = p.mass[1];
    Vector3d const relative = approach * normal + slip * tangent;  // v_i - v_j
    Vector3d const drift(0.03, 0.02, -0.05);
    p.velocity.col(0) = drift + mj / (mi + mj) * relative;
    p.velocity.col(1) = drift - mi / (mi + mj) * relative;
    p.angularVelocity.col(0) << 120.0, -40.0, 75.0;  // [rad/s]
    p.angularVelocity.col(1) << -30.0, 60.0, 10.0;
    return scene;
}

template <class Law>
void checkMomentumConserved(Law const& law, char const* name) {
    solver::Scene scene = obliqueScene();
    auto& p = scene.particles;
    solver::TimeLoop<Law> loop(law, runControl(dt0), scene);
    auto const start = momenta(p);
    double worstLinear = 0.0, worstAngular = 0.0;
    int contactSteps = 0;
    for (int n = 0; n < 400; ++n) {
        loop.advance();
        contactSteps += gapOf(p) < 0.0 ? 1 : 0;
        auto const now = momenta(p);
        worstLinear = std::max(worstLinear, (now.linear - start.linear).norm() / start.linearScale);
        worstAngular = std::max(worstAngular, (now.angular - start.angular).norm() / start.angularScale);
    }
    ASSERT_GT(contactSteps, 10) << name << ": the grains must collide";
    // The collision changed the spins: the angular check is not trivial.
    EXPECT_GT((p.angularVelocity.col(0) - Vector3d(120.0, -40.0, 75.0)).norm(), 1.0) << name;
    std::printf("[ measured ] %s: worst relative change of linear momentum %.2e, of angular momentum %.2e\n", name,
                worstLinear, worstAngular);
    EXPECT_LE(worstLinear, 1e-14) << name;   // docs/physics.md 8 item 4
    EXPECT_LE(worstAngular, 1e-12) << name;  // docs/physics.md 8 item 4, common contact point
}

TEST(Momentum, ConservedInAnObliqueDryCollision) { checkMomentumConserved(dryLaw(), "dry"); }

TEST(Momentum, ConservedInAnObliqueWetCollision) { checkMomentumConserved(wetLaw(), "wet"); }

struct Impulses {
    double normal;           ///< J_n on i [N s]
    double tangential;       ///< |J_t| on i [N s]
    double restitution;
    double slipChange;       ///< change of the relative tangential velocity of the centres [m/s]
    double spinImpulse;      ///< |I_i dw_i| [N m s]
    double worstCapExcess;   ///< max (|f_t| - mu f_contact) / (mu f_contact) over the steps in contact
    double worstSaturation;  ///< max | |f_t| - mu f_contact | / (mu f_contact) over the steps in contact
    int contactSteps;
};

/// Two small grains meeting head-on along x with a relative sliding speed `slip` along y (no spin).
Impulses obliqueImpact(double approach, double slip) {
    double const gap0 = approach * dt0 * 3.5;
    solver::Scene scene = twoGrains(smallDiameter, smallDiameter, false, gap0);
    auto& p = scene.particles;
    p.velocity.col(0) << approach / 2, slip / 2, 0;
    p.velocity.col(1) << -approach / 2, -slip / 2, 0;
    Vector3d const v0 = p.velocity.col(0);
    Vector3d const relative0 = p.velocity.col(0) - p.velocity.col(1);
    auto const law = dryLaw();
    solver::TimeLoop<contact::DryContact> loop(law, runControl(dt0), scene);
    pairloop::PairForceRecord record;
    Impulses out{};
    bool started = false;
    for (int n = 0; n < 100000; ++n) {
        loop.advance(&record);
        EXPECT_EQ(record.normalForce.size(), 1u);
        double const fContact = record.normalForce[0];  // dry: F_n = f_contact
        double const ft = record.tangentialForce[0].norm();
        if (fContact > 0.0) {
            started = true;
            ++out.contactSteps;
            double const cap = mu * fContact;
            out.worstCapExcess = std::max(out.worstCapExcess, (ft - cap) / cap);
            out.worstSaturation = std::max(out.worstSaturation, std::abs(ft - cap) / cap);
        } else {
            EXPECT_EQ(ft, 0.0);  // no repulsive force, no friction
            if (started) break;
        }
    }
    Vector3d const impulse = p.mass[0] * (p.velocity.col(0) - v0);
    Vector3d const relative = p.velocity.col(0) - p.velocity.col(1);
    out.normal = -impulse.x();  // n = -x (from j to i): the repulsion pushes i along -x
    out.tangential = std::hypot(impulse.y(), impulse.z());
    out.restitution = -relative.x() / relative0.x();
    out.slipChange = relative0.y() - relative.y();
    double const inertia = 0.4 * p.mass[0] * p.radius[0] * p.radius[0];
    out.spinImpulse = inertia * p.angularVelocity.col(0).norm();
    return out;
}

TEST(ObliqueImpact, GrossSlidingImpulseRatioIsMu) {
    // docs/physics.md 4.2: gross sliding when v_slip/v_n >= (7/2) mu (1 + e) (1.885 ss clamped); at
    // v_slip/v_n = 5, J_t/J_n = mu within 1 %, the relative tangential velocity changes by
    // mu (1 + e) v_n, and |f_t| <= mu f_contact at every step (relative slack 1e-12).
    double const approach = 0.1;
    auto const r = obliqueImpact(approach, 5.0 * approach);
    ASSERT_GT(r.contactSteps, 5);
    double const ratio = r.tangential / r.normal;
    std::printf("[ measured ] gross sliding: J_t/J_n = %.6f (mu %.2f), e = %.4f, slip change / (mu (1+e) v_n) = %.6f, "
                "|I dw| / (R J_t) = %.6f, worst cap excess %.2e, worst |f_t|/(mu f_c) - 1 %.2e over %d steps\n",
                ratio, mu, r.restitution, r.slipChange / (mu * (1.0 + r.restitution) * approach),
                r.spinImpulse / (0.5 * smallDiameter * r.tangential), r.worstCapExcess, r.worstSaturation, r.contactSteps);
    EXPECT_NEAR(ratio, mu, 0.01 * mu);
    EXPECT_NEAR(r.slipChange, mu * (1.0 + r.restitution) * approach, 0.01 * mu * (1.0 + r.restitution) * approach);
    // Delta(R w) follows from the torque R J_t (lever arm R - h/2, h/R ~ 1e-4).
    EXPECT_NEAR(r.spinImpulse, 0.5 * smallDiameter * r.tangential, 0.01 * 0.5 * smallDiameter * r.tangential);
    EXPECT_LE(r.worstCapExcess, 1e-12);
    // It slides throughout: the force sits on the cap at every step.
    EXPECT_LE(r.worstSaturation, 1e-12);
}

TEST(ObliqueImpact, BelowTheThresholdTheContactSticks) {
    // docs/physics.md 4.2 test 3: below (7/2) mu (1 + e) the impulse ratio stays below mu.
    double const approach = 0.1;
    auto const r = obliqueImpact(approach, 1.0 * approach);
    ASSERT_GT(r.contactSteps, 5);
    double const ratio = r.tangential / r.normal;
    std::printf("[ measured ] sticking (v_slip/v_n = 1): J_t/J_n = %.4f, worst cap excess %.2e\n", ratio, r.worstCapExcess);
    EXPECT_LT(ratio, 0.95 * mu);
    EXPECT_LE(r.worstCapExcess, 1e-12);
}

}  // namespace
