// Binary normal collisions of the linear spring-dashpot, clamped at zero, against the analytic
// restitution and contact time of physics.md 4.1 (table "Binary normal collision").

#include "dem/contact/CollisionTime.hpp"
#include "dem/contact/Laws.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace dem;

// Table 1 of the paper.
constexpr double kn = 1e6, kt = 8e5, gammaN = 0.5, gammaT = 0.5, mu = 0.4, rho = 2600.0, dt0 = 1.2e-7;

contact::DryContact dryLaw(double damping = gammaN) {
    contact::DryContact law{};
    law.normal = {kn, damping};
    law.tangential = {kt, gammaT, mu};
    return law;
}

struct CollisionResult {
    double restitution;
    double contactTime;
};

/// Two grains (or one on a fixed grain) approaching head-on along x at relative speed v0, the first
/// contact at a fraction `phase` of a step; no gravity.
template <class Law>
CollisionResult collide(Law const& law, double di, double dj, bool fixedJ, double v0, double dt, double phase,
                        integrate::DampingVelocity damping = integrate::DampingVelocity::predicted) {
    solver::Scene scene;
    auto& p = scene.particles;
    p.resize(2);
    p.id = {1, 2};
    p.radius << di / 2, dj / 2;
    p.fixed = {0, static_cast<std::uint8_t>(fixedJ ? 1 : 0)};
    double const vi = fixedJ ? v0 : v0 / 2, vj = fixedJ ? 0.0 : -v0 / 2;
    double const gap0 = v0 * dt * (3.0 + phase);  // touch after 3 + phase steps
    p.position.col(0) << 0, 0, 0;
    p.position.col(1) << (di + dj) / 2 + gap0, 0, 0;
    p.velocity.col(0) << vi, 0, 0;
    p.velocity.col(1) << vj, 0, 0;
    p.setDensity(rho);
    solver::RunControl control;
    control.deltaT = dt;
    control.skin = 1e-4;
    control.dampingVelocity = damping;
    control.endStep = 1 << 30;
    solver::TimeLoop<Law> loop(law, control, scene);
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
    double const vAfter = fixedJ ? p.velocity(0, 0) : p.velocity(0, 0) - p.velocity(0, 1);
    return {-vAfter / v0, contactSteps * dt};
}

TEST(BinaryCollision, SmallSmallClampedRestitution) {
    double const d = 0.8e-3;
    double const m = rho * std::numbers::pi / 6 * d * d * d;
    auto const exact = contact::LinearCollision::of(kn, gammaN, m / 2);
    EXPECT_NEAR(exact.restitutionClamped, 0.3465, 5e-4);  // physics.md 4.1 table, ss row
    EXPECT_NEAR(exact.contactTimeClamped, 1.477e-6, 1e-9);
    auto const r = collide(dryLaw(), d, d, false, 0.1, dt0, 0.5);
    EXPECT_NEAR(r.restitution, exact.restitutionClamped, 0.045);  // physics.md 8 item 3, single collision
    EXPECT_NEAR(r.contactTime, exact.contactTimeClamped, 1.01 * dt0);
}

}  // namespace
