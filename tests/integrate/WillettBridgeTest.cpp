// Willett's capillary force (docs/physics.md 3.3) against its closed form, written out here apart
// from the library (Willett et al., Langmuir 16, 2000, eq. 6 with R the harmonic mean radius),
// at several gaps, volumes and size ratios, on one pair and through the pair loop's lanes; and
// two touching grains held by the bridge alone, which come to rest at the overlap k_n h = kappa R.

#include "PairTestSupport.hpp"

#include "dem/contact/Laws.hpp"
#include "dem/contact/cohesion/WillettCapillary.hpp"
#include "dem/pairloop/PairLoop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace dem;
using namespace dem::test;

using WillettContact = contact::ContactLaw<contact::LinearSpringDashpot, contact::CoulombSpringDashpot, contact::WillettCapillary>;

constexpr double surfaceTension = 0.072, contactAngle = 0.0;  // water on glass [N/m], [rad]

contact::WillettCapillary willett(double volume) {
    return {2.0 * std::numbers::pi * surfaceTension * std::cos(contactAngle), volume,
            (1.0 + 0.5 * contactAngle) * std::cbrt(volume)};
}

/// Eq. 6 of Willett et al.: F / (2 pi R gamma cos theta) = 1 / (1 + 2.1 S* + 10 S*^2), S* = (S/2) sqrt(R / V).
double willettEq6(double separation, double ri, double rj, double volume) {
    double const radius = 2.0 * ri * rj / (ri + rj);
    double const scaled = 0.5 * separation * std::sqrt(radius / volume);
    return -2.0 * std::numbers::pi * radius * surfaceTension * std::cos(contactAngle) / (1.0 + 2.1 * scaled + 10.0 * scaled * scaled);
}

TEST(WillettCapillary, ForceFollowsTheClosedForm) {
    for (double const volume : {1e-13, 1.214e-12, 1e-11}) {
        auto const part = willett(volume);
        for (auto const& [ri, rj] : {std::pair{0.4e-3, 0.4e-3}, std::pair{0.4e-3, 0.8e-3}}) {
            for (double const fraction : {0.0, 0.05, 0.2, 0.5, 1.0}) {
                double const gap = fraction * part.ruptureDistance;
                double const expected = willettEq6(gap, ri, rj, volume);
                EXPECT_NEAR(part(gap, ri, rj) / expected, 1.0, 1e-14) << "V " << volume << " g " << gap;
            }
            EXPECT_EQ(part(-1e-7, ri, rj), part(0.0, ri, rj)) << "the full pull in contact";
        }
    }
}

TEST(WillettCapillary, LanesGiveTheOnePairForce) {
    auto const part = willett(1.214e-12);
    double const ri = 0.4e-3, rj = 0.7e-3;
    auto const c = part.constants(ri, rj);
    lanes::Real gap;
    for (int l = 0; l < lanes::width; ++l) gap[l] = (l - 1) * 0.1 * part.ruptureDistance;
    std::array<lanes::Real, 2> const columns{lanes::broadcast(c[0]), lanes::broadcast(c[1])};
    lanes::Real const force = part(gap, columns);
    // The same arithmetic; multiply-adds may be fused differently in the lanes (a few ulps).
    for (int l = 0; l < lanes::width; ++l) EXPECT_NEAR(force[l], part(gap[l], ri, rj), 1e-14 * c[0]) << "lane " << l;
}

TEST(WillettCapillary, TouchingGrainsRestWhereTheSpringCarriesThePull) {
    // Two grains of unequal size joined by a bridge, no gravity, damped: at rest k_n h = kappa R,
    // R = 2 R_i R_j / (R_i + R_j).
    for (auto const& [di, dj] : {std::pair{smallDiameter, smallDiameter}, std::pair{smallDiameter, largeDiameter}}) {
        WillettContact law{};
        law.normal = {kn, gammaN};
        law.tangential = {kt, gammaT, mu};
        law.cohesion = willett(1.214e-12);
        solver::Scene scene = twoGrains(di, dj, false, 0.0);
        bond(scene);
        solver::TimeLoop<WillettContact> loop(law, runControl(dt0), scene);
        for (int n = 0; n < 200000; ++n) loop.advance();
        double const radius = 2.0 * (di / 2) * (dj / 2) / (di / 2 + dj / 2);
        double const expected = law.cohesion.kappa * radius / kn;
        double const overlap = -gapOf(scene.particles);
        std::printf("[ measured ] %.1f / %.1f mm: overlap %.6e m, kappa R / kn %.6e m\n", 1e3 * di, 1e3 * dj, overlap, expected);
        EXPECT_NEAR(overlap / expected, 1.0, 1e-6);
    }
}

}  // namespace
