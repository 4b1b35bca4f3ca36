// The analytic binary collision and the explicit stability limits against the tables of
// docs/physics.md 4.1 and 6.1 (Table 1 parameters of the paper).

#include "dem/contact/CollisionTime.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace {

using dem::contact::LinearCollision;
using dem::contact::StabilityLimits;

// Table 1 of the paper (docs/physics.md 1).
constexpr double kn = 1e6, kt = 8e5, gammaN = 0.5, gammaT = 0.5, rho = 2600.0, eta = 0.2;
constexpr double meanDiameter = 1.0667e-3;            // docs/physics.md 1
constexpr double roughness = 1e-3 * meanDiameter;      // docs/physics.md "Decisions"

double mass(double d) { return rho * std::numbers::pi / 6.0 * d * d * d; }
double effective(double mi, double mj) { return mi * mj / (mi + mj); }

struct Row41 {
    char const* name;
    double effectiveMass;
    double contactTime, restitution, contactTimeClamped, restitutionClamped;  // [s], [-]
};

TEST(LinearCollision, MatchesTable41) {
    double const ms = mass(0.8e-3), ml = mass(1.6e-3);
    // docs/physics.md 4.1 table: t_c (us), e, t_c' (us), e' for ss, sl, ll, 0.8 and 1.6 on a fixed base.
    Row41 const rows[] = {
        {"ss", effective(ms, ms), 2.047e-6, 0.2302, 1.477e-6, 0.3465},
        {"sl", effective(ms, ml), 2.608e-6, 0.3491, 2.071e-6, 0.4335},
        {"ll", effective(ml, ml), 5.306e-6, 0.6214, 4.798e-6, 0.6504},
        {"0.8 on base", ms, 2.749e-6, 0.3731, 2.217e-6, 0.4515},
        {"1.6 on base", ml, 7.460e-6, 0.7157, 6.957e-6, 0.7321},
    };
    for (auto const& r : rows) {
        auto const c = LinearCollision::of(kn, gammaN, r.effectiveMass);
        // The table gives 4 digits, computed from rounded intermediates (m_eff to 4 digits): one
        // unit of the last digit (ll: t_c = 5.3055 us against the table's 5.306).
        EXPECT_NEAR(c.contactTime, r.contactTime, 1e-9) << r.name;
        EXPECT_NEAR(c.restitution, r.restitution, 1e-4) << r.name;
        EXPECT_NEAR(c.contactTimeClamped, r.contactTimeClamped, 1e-9) << r.name;
        EXPECT_NEAR(c.restitutionClamped, r.restitutionClamped, 1e-4) << r.name;
    }
    // docs/physics.md 4.1 worked example (ss): omega0 = 1.694e6 rad/s, beta = 7.173e5 1/s.
    auto const ss = LinearCollision::of(kn, gammaN, effective(ms, ms));
    EXPECT_NEAR(ss.omega0, 1.694e6, 0.001e6);
    EXPECT_NEAR(ss.beta, 7.173e5, 0.001e5);
    // Undamped: e = 1, t_c = pi / omega0.
    auto const elastic = LinearCollision::of(kn, 0.0, effective(ms, ms));
    EXPECT_DOUBLE_EQ(elastic.restitution, 1.0);
    EXPECT_DOUBLE_EQ(elastic.restitutionClamped, 1.0);
    EXPECT_DOUBLE_EQ(elastic.contactTimeClamped, std::numbers::pi / elastic.omega0);
}

struct Row61 {
    char const* name;
    double effectiveMass, lubricationAtContact;
    double undamped, dampedNormal, dashpot, tangential, lubrication;  // [s]
};

TEST(StabilityLimits, MatchTable61) {
    double const ms = mass(0.8e-3), ml = mass(1.6e-3);
    auto c0 = [](double ri, double rj) { return 1.5 * std::numbers::pi * ri * rj * eta / roughness; };
    // docs/physics.md 6.1 table, columns ss, sl, ll: 2/omega0; damped normal; 2 m_eff/gamma_n; tangential
    // with rotation; lubrication at contact with delta_0 = 1e-3 <d>.
    Row61 const rows[] = {
        {"ss", effective(ms, ms), c0(0.4e-3, 0.4e-3), 1.181e-6, 0.782e-6, 1.39e-6, 0.318e-6, 4.93e-6},
        {"sl", effective(ms, ml), c0(0.4e-3, 0.8e-3), 1.574e-6, 1.152e-6, 2.48e-6, 0.504e-6, 4.38e-6},
        {"ll", effective(ml, ml), c0(0.8e-3, 0.8e-3), 3.34e-6, 2.877e-6, 11.2e-6, 1.466e-6, 9.86e-6},
    };
    constexpr double tolerance = 0.005;  // 0.5 %, the brief of issue 3 (the table has 3-4 digits)
    for (auto const& r : rows) {
        auto const s = StabilityLimits::of(kn, gammaN, kt, gammaT, r.effectiveMass, r.lubricationAtContact);
        EXPECT_NEAR(s.undampedSpring, r.undamped, tolerance * r.undamped) << r.name;
        EXPECT_NEAR(s.dampedNormal, r.dampedNormal, tolerance * r.dampedNormal) << r.name;
        EXPECT_NEAR(s.normalDashpot, r.dashpot, tolerance * r.dashpot) << r.name;
        EXPECT_NEAR(s.tangential, r.tangential, tolerance * r.tangential) << r.name;
        EXPECT_NEAR(s.lubrication, r.lubrication, tolerance * r.lubrication) << r.name;
    }
    // docs/physics.md 6.1: the binding constraint is the ss tangential mode, dt/dt_crit = 0.378 at dt = 1.2e-7 s.
    auto const ss = StabilityLimits::of(kn, gammaN, kt, gammaT, effective(ms, ms), c0(0.4e-3, 0.4e-3));
    EXPECT_DOUBLE_EQ(ss.binding(), ss.tangential);
    EXPECT_NEAR(1.2e-7 / ss.binding(), 0.378, 0.002);
    // A dry pair has no lubrication limit.
    EXPECT_TRUE(std::isinf(StabilityLimits::of(kn, gammaN, kt, gammaT, ms, 0.0).lubrication));
}

}  // namespace
