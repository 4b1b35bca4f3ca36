// Static force-law evaluation on prescribed geometry (docs/physics.md 8 item 1: relative 1e-12),
// part by part and through the ContactLaw composer, including the bridge hysteresis states
// (docs/physics.md 3, 4.5.1 and 4.6.1).

#include "dem/contact/Laws.hpp"
#include "dem/contact/PaperLaw.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <vector>

namespace {

using namespace dem::contact;
using Eigen::Vector3d;

// Table 1 of the paper (docs/physics.md 1).
constexpr double kn = 1e6, kt = 8e5, gammaN = 0.5, gammaT = 0.5, mu = 0.4, eta = 0.2;
// docs/physics.md "Decisions": kappa = sigma_c <d> = 117.52 Pa x 1.0667 mm; V_b = (0.1 <d>)^3;
// delta_0 = 1e-3 <d>; c = 0.9 in lambda (docs/physics.md 2.2).
constexpr double meanDiameter = 1.0667e-3;
constexpr double kappa = 117.52 * meanDiameter;
constexpr double bridgeVolume = 1.214e-12;
constexpr double lambdaFactor = 0.9;
constexpr double roughness = 1e-3 * meanDiameter;
// docs/physics.md 8 item 1.
constexpr double tolerance = 1e-12;

double relativeError(double a, double b) {
    double const scale = std::max(std::abs(a), std::abs(b));
    return scale == 0.0 ? 0.0 : std::abs(a - b) / scale;
}

RichefeuCapillary capillary() {
    RichefeuCapillary c;
    c.kappa = kappa;
    c.bridgeVolume = bridgeVolume;
    c.lambdaFactor = lambdaFactor;
    c.ruptureDistance = RichefeuCapillary::ruptureDistanceOf(bridgeVolume, 0.0);  // theta = 0 (Table 1)
    return c;
}

/// The paper's law (libs/contact PaperLaw.hpp), checked here against this file's own constants.
template <class Law>
Law makeLaw() {
    Law law = paperLaw<Law>();
    EXPECT_EQ(law.normal.stiffness, kn);
    EXPECT_EQ(law.tangential.stiffness, kt);
    EXPECT_EQ(law.tangential.friction, mu);
    EXPECT_EQ(law.normal.damping, gammaN);
    EXPECT_EQ(law.tangential.damping, gammaT);
    if constexpr (Law::hasCohesion) {
        EXPECT_EQ(law.cohesion.kappa, capillary().kappa);
        EXPECT_EQ(law.cohesion.ruptureDistance, capillary().ruptureDistance);
        EXPECT_EQ(law.cohesion.lambdaFactor, lambdaFactor);
    }
    if constexpr (Law::hasViscous) {
        EXPECT_EQ(law.viscous.viscosity, eta);
        EXPECT_EQ(law.viscous.roughness, roughness);
    }
    return law;
}

/// Eq. 3 written out independently of the library: f_c = -kappa sqrt(RiRj) exp(-g/lambda) with
/// lambda = c h(r) sqrt(V_b/R'), h(r) = r^(-1/2), on [0, d_rupt]; -kappa R at contact; 0 beyond.
double capillaryEq3(double gap, double ri, double rj) {
    double const dRupt = std::cbrt(bridgeVolume);                      // eq. 4, theta = 0
    double const reduced = 2.0 * ri * rj / (ri + rj);                  // R'
    double const ratio = std::max(ri, rj) / std::min(ri, rj);          // r
    double const lambda = lambdaFactor * std::pow(ratio, -0.5) * std::sqrt(bridgeVolume / reduced);
    double const pull = kappa * std::sqrt(ri * rj);
    if (gap <= 0.0) return -pull;
    if (gap <= dRupt) return -pull * std::exp(-gap / lambda);
    return 0.0;
}

/// Eq. 6's coefficient (docs/physics.md 3): c = (3/2) pi R^2 eta / delta_0 at contact,
/// (3/2) pi R^2 eta / (g + delta_0) for 0 < g <= d_rupt.
double viscousEq6(double gap, double ri, double rj) {
    double const prefactor = 1.5 * std::numbers::pi * ri * rj * eta;
    return gap <= 0.0 ? prefactor / roughness : prefactor / (gap + roughness);
}

/// The gap grid of docs/physics.md 4.5.1: from -1e-6 m to 1.2 d_rupt.
std::vector<double> gapGrid() {
    double const dRupt = std::cbrt(bridgeVolume);
    std::vector<double> gaps;
    for (int k = 0; k <= 240; ++k) gaps.push_back(-1e-6 + (1.2 * dRupt + 1e-6) * k / 240.0);
    gaps.push_back(0.0);
    gaps.push_back(dRupt);
    return gaps;
}

struct PairSizes {
    char const* name;
    double ri, rj;
};
// The paper's two sizes, d = 0.8 and 1.6 mm (docs/physics.md 1).
std::vector<PairSizes> const pairs = {{"ss", 0.4e-3, 0.4e-3}, {"sl", 0.4e-3, 0.8e-3}, {"ll", 0.8e-3, 0.8e-3}};

PairGeometry geometryAt(double gap, double ri, double rj) { return {Vector3d::UnitX(), gap, ri, rj}; }

// ---------------------------------------------------------------------------------------------
// Normal part.

TEST(NormalForce, SpringDashpotWhileRepulsive) {
    LinearSpringDashpot const normal{kn, gammaN};
    for (double h : {1e-10, 1e-8, 1e-6}) {
        for (double rate : {-0.5, -0.01, 0.0, 0.5 * kn * h / gammaN}) {
            double const expected = kn * h - gammaN * rate;  // docs/physics.md 3, f_contact
            EXPECT_LE(relativeError(normal(h, rate), expected), tolerance) << "h " << h << " rate " << rate;
        }
    }
}

TEST(NormalForce, ClampedAtZeroWhenTheDashpotPullsHarder) {
    // docs/physics.md "Decisions": f_contact = max(0, kn h - gammaN dg/dt): zero when kn h < gammaN dg/dt.
    LinearSpringDashpot const normal{kn, gammaN};
    for (double h : {1e-10, 1e-8, 1e-6}) {
        double const threshold = kn * h / gammaN;
        EXPECT_EQ(normal(h, 1.0001 * threshold), 0.0);
        EXPECT_EQ(normal(h, 10.0 * threshold), 0.0);
        EXPECT_GT(normal(h, 0.9999 * threshold), 0.0);
    }
}

// ---------------------------------------------------------------------------------------------
// Tangential part.

TEST(TangentialForce, SpringAndDashpotBelowTheCap) {
    CoulombSpringDashpot const tangential{kt, gammaT, mu};
    Vector3d const n = Vector3d(1, 2, -0.5).normalized();
    Vector3d const vt = Vector3d(0.3, -0.1, 0.2).cross(n);  // in the tangent plane
    Vector3d spring = Vector3d::Zero();
    double const dt = 1.2e-7;
    double const fContact = 10.0;  // far above |f_t*|: no slip
    Vector3d const f1 = tangential(n, vt, fContact, dt, spring);
    Vector3d const expected1 = -kt * dt * vt - gammaT * vt;  // docs/physics.md 3: delta_t += v_t dt; f* = -kt delta - gt v_t
    EXPECT_LE((f1 - expected1).norm(), tolerance * expected1.norm());
    EXPECT_LE((spring - dt * vt).norm(), tolerance * dt * vt.norm());
    Vector3d const f2 = tangential(n, vt, fContact, dt, spring);
    Vector3d const expected2 = -kt * 2.0 * dt * vt - gammaT * vt;
    EXPECT_LE((f2 - expected2).norm(), tolerance * expected2.norm());
}

TEST(TangentialForce, SpringTurnsIntoTheNewTangentPlaneKeepingItsLength) {
    // docs/physics.md 3: "Re-project onto the current tangent plane and keep its magnitude (rotate with n)."
    CoulombSpringDashpot const tangential{kt, gammaT, mu};
    Vector3d const n1 = Vector3d(0.2, -1.0, 0.4).normalized();
    Vector3d const stretch = 3e-9 * Vector3d(1.0, 0.7, -0.3).cross(n1).normalized();
    for (double angle : {1e-6, 1e-3, 0.1, 0.7}) {
        Vector3d const axis = Vector3d(0.5, 0.5, 1.0).normalized();
        Vector3d const n2 = Eigen::AngleAxisd(angle, axis) * n1;
        Vector3d spring = stretch;
        Vector3d const f = tangential(n2, Vector3d::Zero(), 1.0, 1.2e-7, spring);
        EXPECT_LE(std::abs(spring.dot(n2)), tolerance * stretch.norm()) << "angle " << angle;
        EXPECT_LE(relativeError(spring.norm(), stretch.norm()), tolerance) << "angle " << angle;
        EXPECT_LE((f + kt * spring).norm(), tolerance * kt * stretch.norm()) << "angle " << angle;
        // The direction is the projection of the old stretch.
        Vector3d const projected = stretch - stretch.dot(n2) * n2;
        EXPECT_LE((spring.normalized() - projected.normalized()).norm(), 1e-12) << "angle " << angle;
    }
}

TEST(TangentialForce, CoulombCapAndReset) {
    // docs/physics.md 3: if |f_t*| > mu f_contact, f_t = mu f_contact f_t*/|f_t*| and
    // delta_t = -(f_t + gamma_t v_t)/k_t.
    CoulombSpringDashpot const tangential{kt, gammaT, mu};
    Vector3d const n = Vector3d::UnitZ();
    Vector3d const vt(0.05, -0.02, 0.0);
    Vector3d const stretch(2e-6, 1e-6, 0.0);
    double const dt = 1.2e-7;
    for (double fContact : {1e-3, 1e-2, 0.1}) {
        Vector3d spring = stretch;
        Vector3d const trial = -kt * (stretch + dt * vt) - gammaT * vt;
        ASSERT_GT(trial.norm(), mu * fContact);
        Vector3d const f = tangential(n, vt, fContact, dt, spring);
        EXPECT_LE(relativeError(f.norm(), mu * fContact), tolerance) << fContact;
        EXPECT_LE((f.normalized() - trial.normalized()).norm(), tolerance) << fContact;
        Vector3d const reset = -(f + gammaT * vt) / kt;
        EXPECT_LE((spring - reset).norm(), tolerance * reset.norm()) << fContact;
        // After the reset the trial force of the same step is the capped force.
        EXPECT_LE((-kt * spring - gammaT * vt - f).norm(), tolerance * f.norm()) << fContact;
    }
    // No repulsive force, no friction (the cap uses f_contact only, docs/physics.md "Decisions").
    Vector3d spring = stretch;
    EXPECT_EQ(tangential(n, vt, 0.0, dt, spring).norm(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Capillary part (eq. 3) and viscous part (eq. 6).

TEST(TangentialForce, AnOverflowingTrialForceIsNotANumberOnLanesAndOnOnePair) {
    // kt 1e300: |f_t*|^2 overflows. The cap must give NaN (a numerical failure the run stops on)
    // in every build, not 1/sqrt(inf) = 0, a silent zero force (robustness:Hostile ktHuge).
    dem::contact::CoulombSpringDashpot const part{1e300, 0.0, 0.4};
    double sx = 1e-10, sy = 0.0, sz = 0.0, fx = 0.0, fy = 0.0, fz = 0.0;
    part.cap(0.0, 0.0, 0.0, 1.0, part.compliance(), sx, sy, sz, fx, fy, fz);
    EXPECT_TRUE(std::isnan(fx));
    using dem::lanes::Real;
    Real lx = Real{} + 1e-10, ly{}, lz{}, gx, gy, gz;
    part.cap(Real{}, Real{}, Real{}, Real{} + 1.0, part.compliance(), lx, ly, lz, gx, gy, gz);
    for (int l = 0; l < dem::lanes::width; ++l) EXPECT_TRUE(std::isnan(gx[l])) << l;
}

TEST(Capillary, DecayLengthAndRuptureDistanceMatchTable22) {
    auto const c = capillary();
    // docs/physics.md 2.2 table, lambda column (4 digits: the table used V_b = (0.1 <d>)^3 unrounded,
    // 1.2137e-12, so the rounding of V_b and of the table allows 3e-4 relative).
    EXPECT_NEAR(c.decayLength(0.4e-3, 0.4e-3), 4.957e-5, 3e-4 * 4.957e-5);  // ss row
    EXPECT_NEAR(c.decayLength(0.4e-3, 0.8e-3), 3.036e-5, 3e-4 * 3.036e-5);  // sl row
    EXPECT_NEAR(c.decayLength(0.8e-3, 0.4e-3), 3.036e-5, 3e-4 * 3.036e-5);  // sl, symmetric
    EXPECT_NEAR(c.decayLength(0.8e-3, 0.8e-3), 3.505e-5, 3e-4 * 3.505e-5);  // ll row
    // d_rupt = 0.1 <d> = 0.1067 mm (docs/physics.md 0 and 2.2).
    EXPECT_NEAR(c.ruptureDistance, 0.1067e-3, 1e-3 * 0.1067e-3);
    // d_rupt / lambda column of docs/physics.md 2.2: 2.152 / 3.514 / 3.043.
    EXPECT_NEAR(c.ruptureDistance / c.decayLength(0.4e-3, 0.4e-3), 2.152, 1e-3);
    EXPECT_NEAR(c.ruptureDistance / c.decayLength(0.4e-3, 0.8e-3), 3.514, 1e-3);
    EXPECT_NEAR(c.ruptureDistance / c.decayLength(0.8e-3, 0.8e-3), 3.043, 1e-3);
}

TEST(Capillary, ForceOnTheGapGridMatchesEq3) {
    // docs/physics.md 4.5.1: grid from -1e-6 to 1.2 d_rupt, relative 1e-12, through the part and through
    // the composer with a bridged pair (the composer gates at d_rupt).
    auto const part = capillary();
    auto const law = makeLaw<CapillaryContact>();
    for (auto const& pair : pairs) {
        for (double gap : gapGrid()) {
            double const expected = capillaryEq3(gap, pair.ri, pair.rj);
            if (gap <= part.ruptureDistance) {
                EXPECT_LE(relativeError(part(gap, pair.ri, pair.rj), expected), tolerance) << pair.name << " g " << gap;
            }
            PairState state;
            state.bridge = 1;  // a bridge formed at an earlier contact
            PairForce const f = law(geometryAt(gap, pair.ri, pair.rj), {0.0, Vector3d::Zero()}, state, 1.2e-7);
            double const cohesive = f.normal - f.contactForce;
            EXPECT_LE(relativeError(cohesive, expected), tolerance) << pair.name << " g " << gap;
            EXPECT_EQ(state.bridge, gap <= part.ruptureDistance ? 1 : 0) << pair.name << " g " << gap;
            if (gap < 0.0) EXPECT_LE(relativeError(f.contactForce, -kn * gap), tolerance) << pair.name;
            else EXPECT_EQ(f.contactForce, 0.0) << pair.name;
        }
    }
}

TEST(Capillary, ContinuousAtContact) {
    // docs/physics.md 3 continuity table: f_c = -kappa R from both sides of g = 0.
    auto const part = capillary();
    for (auto const& pair : pairs) {
        double const atContact = -kappa * std::sqrt(pair.ri * pair.rj);
        EXPECT_LE(relativeError(part(0.0, pair.ri, pair.rj), atContact), tolerance) << pair.name;
        EXPECT_LE(relativeError(part(-1e-15, pair.ri, pair.rj), atContact), tolerance) << pair.name;
        EXPECT_LE(relativeError(part(1e-18, pair.ri, pair.rj), atContact), tolerance) << pair.name;
    }
    // docs/physics.md 2.1: f_c0 = kappa R = 5.01e-5 N (ss), 7.09e-5 (sl), 1.00e-4 (ll).
    EXPECT_NEAR(-part(0.0, 0.4e-3, 0.4e-3), 5.01e-5, 0.01e-5);
    EXPECT_NEAR(-part(0.0, 0.4e-3, 0.8e-3), 7.09e-5, 0.01e-5);
    EXPECT_NEAR(-part(0.0, 0.8e-3, 0.8e-3), 1.00e-4, 0.01e-4);
}

TEST(Viscous, CoefficientOnTheGapGridMatchesEq6) {
    BridgeViscous const viscous{eta, roughness};
    for (auto const& pair : pairs) {
        for (double gap : gapGrid()) {
            if (gap > std::cbrt(bridgeVolume)) continue;  // beyond d_rupt the composer gates it off
            double const expected = viscousEq6(gap, pair.ri, pair.rj);
            EXPECT_LE(relativeError(viscous.coefficient(gap, pair.ri, pair.rj), expected), tolerance) << pair.name << " g " << gap;
            // f_v = -c(g) dg/dt: it opposes the normal motion (docs/physics.md 3, "Sign").
            EXPECT_LE(relativeError(viscous(gap, 0.3, pair.ri, pair.rj), -0.3 * expected), tolerance);
            EXPECT_LE(relativeError(viscous(gap, -0.3, pair.ri, pair.rj), 0.3 * expected), tolerance);
        }
    }
}

TEST(Viscous, BranchesMeetAtContact) {
    // docs/physics.md 3 continuity table: both branches give (3/2) pi R^2 eta / delta_0 at g = 0.
    BridgeViscous const viscous{eta, roughness};
    for (auto const& pair : pairs) {
        double const atContact = 1.5 * std::numbers::pi * pair.ri * pair.rj * eta / roughness;
        EXPECT_LE(relativeError(viscous.coefficient(0.0, pair.ri, pair.rj), atContact), tolerance);
        EXPECT_LE(relativeError(viscous.coefficient(-1e-9, pair.ri, pair.rj), atContact), tolerance);
        EXPECT_LE(relativeError(viscous.coefficient(1e-20, pair.ri, pair.rj), atContact), tolerance);
    }
    // docs/physics.md 2.3 table: c0 = 0.141 (ss), 0.283 (sl), 0.565 (ll) N s/m.
    EXPECT_NEAR(viscous.coefficient(0.0, 0.4e-3, 0.4e-3), 0.141, 0.001);
    EXPECT_NEAR(viscous.coefficient(0.0, 0.4e-3, 0.8e-3), 0.283, 0.001);
    EXPECT_NEAR(viscous.coefficient(0.0, 0.8e-3, 0.8e-3), 0.565, 0.001);
}

// ---------------------------------------------------------------------------------------------
// The composer: bridge hysteresis, dry contact, contact end.

TEST(ContactLaw, BridgeHysteresis) {
    // docs/physics.md 3 "Bridge state" and 4.5.1: approaching from g > 0 without a prior contact gives
    // f_c = f_v = 0; after touching the bridge persists up to d_rupt and then disappears; it
    // re-forms only on the next contact.
    auto const law = makeLaw<WetContact>();
    double const ri = 0.4e-3, rj = 0.8e-3;
    double const dRupt = law.reach();
    double const dt = 1.2e-7;
    PairState state;
    auto evaluate = [&](double gap, double rate) {
        return law(geometryAt(gap, ri, rj), {rate, Vector3d::Zero()}, state, dt);
    };
    auto wetForce = [&](double gap, double rate) {
        return capillaryEq3(gap, ri, rj) - viscousEq6(gap, ri, rj) * rate;
    };
    for (int pass = 0; pass < 2; ++pass) {
        // Approach: no bridge, no force, however close.
        for (double gap : {1.5 * dRupt, dRupt, 0.5 * dRupt, 1e-9, 1e-15}) {
            PairForce const f = evaluate(gap, -0.1);
            EXPECT_EQ(f.normal, 0.0) << "pass " << pass << " approaching at g " << gap;
            EXPECT_EQ(f.tangential.norm(), 0.0);
            EXPECT_EQ(state.bridge, 0) << "pass " << pass << " g " << gap;
        }
        // Contact: the bridge forms.
        PairForce const touch = evaluate(-1e-9, -0.1);
        EXPECT_EQ(state.bridge, 1);
        EXPECT_EQ(state.contact, 1);
        double const expectedTouch = std::max(0.0, kn * 1e-9 + gammaN * 0.1) + wetForce(-1e-9, -0.1);
        EXPECT_LE(relativeError(touch.normal, expectedTouch), tolerance);
        // Separation: the bridge holds up to d_rupt, its force that of eqs. 3 and 6.
        for (double gap : {0.0, 1e-9, 0.3 * dRupt, 0.9 * dRupt, dRupt}) {
            PairForce const f = evaluate(gap, 0.05);
            EXPECT_EQ(state.bridge, 1) << "pass " << pass << " separating at g " << gap;
            EXPECT_EQ(f.contactForce, 0.0);
            EXPECT_LE(relativeError(f.normal, wetForce(gap, 0.05)), tolerance) << "g " << gap;
            EXPECT_LT(f.normal, 0.0);  // tensile
        }
        // Rupture.
        PairForce const broken = evaluate(dRupt * (1.0 + 1e-9), 0.05);
        EXPECT_EQ(state.bridge, 0);
        EXPECT_EQ(broken.normal, 0.0);
        PairForce const later = evaluate(0.5 * dRupt, 0.05);
        EXPECT_EQ(later.normal, 0.0);
        EXPECT_EQ(state.bridge, 0);
    }
}

TEST(ContactLaw, DryContactIgnoresEverythingBeyondContact) {
    auto const law = makeLaw<DryContact>();
    EXPECT_EQ(law.reach(), 0.0);
    static_assert(!DryContact::hasCohesion && !DryContact::hasViscous);
    PairState state;
    state.bridge = 1;  // even a (meaningless) bridge flag changes nothing
    state.tangentialSpring = Vector3d(1e-9, 0, 0);
    state.contact = 1;
    for (double gap : {1e-15, 1e-9, 1e-5, 1e-3}) {
        PairForce const f = law(geometryAt(gap, 0.4e-3, 0.4e-3), {-0.2, Vector3d(0, 0.1, 0)}, state, 1.2e-7);
        EXPECT_EQ(f.normal, 0.0) << gap;
        EXPECT_EQ(f.contactForce, 0.0);
        EXPECT_EQ(f.tangential.norm(), 0.0);
        EXPECT_EQ(state.contact, 0);
        EXPECT_EQ(state.tangentialSpring.norm(), 0.0);  // docs/physics.md 3: when h = 0, delta_t = 0
        EXPECT_FALSE(law.interacts(gap, state));
    }
    EXPECT_TRUE(law.interacts(-1e-9, state));
}

TEST(ContactLaw, ContactEndResetsTheSpring) {
    // docs/physics.md 3: "When h = 0, delta_t = 0 and f_t = 0", also for a bridged wet pair.
    auto const law = makeLaw<WetContact>();
    PairState state;
    Vector3d const vt(0, 0.01, 0);
    PairForce const inContact = law(geometryAt(-1e-8, 0.4e-3, 0.4e-3), {0.0, vt}, state, 1.2e-7);
    EXPECT_GT(inContact.tangential.norm(), 0.0);
    EXPECT_GT(state.tangentialSpring.norm(), 0.0);
    PairForce const apart = law(geometryAt(1e-8, 0.4e-3, 0.4e-3), {0.0, vt}, state, 1.2e-7);
    EXPECT_EQ(apart.tangential.norm(), 0.0);
    EXPECT_EQ(state.tangentialSpring.norm(), 0.0);
    EXPECT_EQ(state.contact, 0);
    EXPECT_EQ(state.bridge, 1);
    EXPECT_LE(relativeError(apart.normal, capillaryEq3(1e-8, 0.4e-3, 0.4e-3)), tolerance);
}

TEST(ContactLaw, FrictionCapUsesTheRepulsiveForceOnly) {
    // docs/physics.md "Decisions" and 3: |f_t| <= mu f_contact, not mu (f_contact + kappa R).
    auto const law = makeLaw<WetContact>();
    PairState state;
    double const h = 1e-9, ri = 0.4e-3;
    PairForce const f = law(geometryAt(-h, ri, ri), {0.0, Vector3d(0, 0.5, 0)}, state, 1.2e-7);
    EXPECT_LE(relativeError(f.contactForce, kn * h), tolerance);
    EXPECT_LE(relativeError(f.tangential.norm(), mu * kn * h), tolerance);
    EXPECT_LE(relativeError(f.normal, kn * h - kappa * ri), tolerance);  // no normal motion: no f_v
}

}  // namespace
