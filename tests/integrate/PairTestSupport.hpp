#pragma once
/// \file PairTestSupport.hpp
/// Shared set-up of the integration tests: the paper's parameters, the compiled laws with them,
/// and a scene of two grains (or one on a fixed grain) without gravity.

#include "dem/contact/Laws.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <cmath>
#include <numbers>

namespace dem::test {

// Table 1 of the paper (docs/physics.md 1).
inline constexpr double kn = 1e6, kt = 8e5, gammaN = 0.5, gammaT = 0.5, mu = 0.4, rho = 2600.0, eta = 0.2;
inline constexpr double dt0 = 1.2e-7;  // [s]
inline constexpr double smallDiameter = 0.8e-3, largeDiameter = 1.6e-3;
// docs/physics.md "Decisions": kappa = sigma_c <d>, V_b = (0.1 <d>)^3, delta_0 = 1e-3 <d>, c = 0.9 (2.2).
inline constexpr double meanDiameter = 1.0667e-3;
inline constexpr double kappa = 117.52 * meanDiameter;
inline constexpr double bridgeVolume = 1.214e-12;
inline constexpr double roughness = 1e-3 * meanDiameter;

inline double grainMass(double d) { return rho * std::numbers::pi / 6.0 * d * d * d; }  // docs/physics.md 1
inline double effectiveMass(double di, double dj, bool fixedJ) {
    double const mi = grainMass(di), mj = grainMass(dj);
    return fixedJ ? mi : mi * mj / (mi + mj);  // against a fixed grain m_eff = m (docs/physics.md 1)
}

inline contact::DryContact dryLaw(double damping = gammaN, double friction = mu) {
    contact::DryContact law{};
    law.normal = {kn, damping};
    law.tangential = {kt, gammaT, friction};
    return law;
}

inline contact::RichefeuCapillary capillaryPart(double cohesion = kappa) {
    contact::RichefeuCapillary c;
    c.kappa = cohesion;
    c.bridgeVolume = bridgeVolume;
    c.lambdaFactor = 0.9;
    c.ruptureDistance = contact::RichefeuCapillary::ruptureDistanceOf(bridgeVolume, 0.0);  // theta = 0
    return c;
}

/// `model richefeu; viscosity 0;`
inline contact::CapillaryContact capillaryLaw(double damping = gammaN) {
    contact::CapillaryContact law{};
    law.normal = {kn, damping};
    law.tangential = {kt, gammaT, mu};
    law.cohesion = capillaryPart();
    return law;
}

/// The paper's wet law; cohesion = 0 switches the capillary force off (docs/physics.md 4.6.2).
inline contact::WetContact wetLaw(double cohesion = kappa, double viscosity = eta) {
    contact::WetContact law{};
    law.normal = {kn, gammaN};
    law.tangential = {kt, gammaT, mu};
    law.cohesion = capillaryPart(cohesion);
    law.viscous = {viscosity, roughness};
    return law;
}

/// Two grains of diameters di, dj (ids 1, 2) at rest, i at the origin, j on +x at gap `gap`
/// (computed so that gap 0 is exactly 0 in the law), no gravity. j may be fixed.
inline solver::Scene twoGrains(double di, double dj, bool fixedJ, double gap) {
    solver::Scene scene;
    auto& p = scene.particles;
    p.resize(2);
    p.id = {1, 2};
    p.radius << di / 2, dj / 2;
    p.fixed = {0, static_cast<std::uint8_t>(fixedJ ? 1 : 0)};
    p.position.col(0).setZero();
    p.position.col(1) << (p.radius[0] + p.radius[1]) + gap, 0, 0;
    p.setDensity(rho);
    return scene;
}

/// The pair of twoGrains joined by a liquid bridge formed at an earlier contact: the restart
/// history a TimeLoop starts from (a fresh start's first force evaluation changes no pair state).
inline void bond(solver::Scene& scene) {
    scene.history.resize(1);
    scene.history.ids[0] = {scene.particles.id[0], scene.particles.id[1]};
    scene.history.bridge[0] = 1;
}

/// A 0.8 mm sphere (index 0) at rest on a flat frictional wall: a fixed grain of radius
/// `wallRadius` (index 1) under it, touching at its top (gap 0 up to round-off), the incline
/// made by tilting gravity by alpha (boundary::Gravity::inclined: the incline normal is z).
inline solver::Scene sphereOnWall(double alphaDegrees, double wallRadius) {
    solver::Scene scene;
    auto& p = scene.particles;
    p.resize(2);
    p.id = {1, 2};
    p.radius << smallDiameter / 2, wallRadius;
    p.fixed = {0, 1};
    p.position.col(1) << 0, 0, -wallRadius;
    p.position.col(0) << 0, 0, p.radius[0];
    p.setDensity(rho);
    scene.gravity = boundary::Gravity::inclined(9.81, alphaDegrees);
    return scene;
}

/// Advances `loop` (over `p`) from step 1 to step n2, recording the pair forces every 16th step
/// after n1 and handing them to sample(record); returns grain 0's downhill velocity and position
/// (x) at step n1.
struct DownhillAt {
    double velocity, position;
};
template <class Loop, class Sample>
DownhillAt advanceSampling(Loop& loop, ParticleArrays const& p, long n1, long n2, Sample&& sample) {
    pairloop::PairForceRecord record;
    DownhillAt at{0.0, 0.0};
    for (long n = 1; n <= n2; ++n) {
        bool const recordNow = n > n1 && n % 16 == 0;
        loop.advance(recordNow ? &record : nullptr);
        if (n == n1) at = {p.velocity(0, 0), p.position(0, 0)};
        if (recordNow) sample(record);
    }
    return at;
}

inline solver::RunControl runControl(double dt, integrate::DampingVelocity damping = integrate::DampingVelocity::predicted) {
    solver::RunControl control;
    control.deltaT = dt;
    control.skin = 1e-4;  // [m], larger than any travel in these tests: no rebuild needed
    control.dampingVelocity = damping;
    control.endStep = 1 << 30;
    return control;
}

/// The gap of the pair (grains 0 and 1) [m].
inline double gapOf(ParticleArrays const& p) {
    return (p.position.col(0) - p.position.col(1)).norm() - (p.radius[0] + p.radius[1]);
}

}  // namespace dem::test
