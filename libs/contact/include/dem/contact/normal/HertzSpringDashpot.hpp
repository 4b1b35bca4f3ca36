#pragma once
/// \file HertzSpringDashpot.hpp

#include "dem/contact/PairGeometry.hpp"
#include "dem/simd/Lanes.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace dem::contact {

/// Normal force of two elastic spheres in contact (Hertz), with a dashpot whose coefficient grows
/// as the contact's stiffness does, clamped at zero like the linear law (docs/physics.md 3.2):
///   f_contact = max(0, (4/3) E* sqrt(R*) h^(3/2) - zeta sqrt((4/3) E* sqrt(R*) m*) h^(1/4) dg/dt)  [N]
///   E* = E / (2 (1 - nu^2)),  R* = R_i R_j / (R_i + R_j),  m* = m_i m_j / (m_i + m_j),
///   m = rho (4/3) pi R^3.
/// The damping has the form of LIGGGHTS' `hertz/history` (-2 sqrt(5/6) beta sqrt(S_n m*), S_n =
/// 2 E* sqrt(R* h), which is zeta = -sqrt(5) beta), under which the restitution coefficient does
/// not depend on the impact speed. LIGGGHTS takes beta = ln e / sqrt(ln^2 e + pi^2), the linear
/// spring's relation, which gives another restitution than e with a Hertz spring (and another
/// again with the clamp); here zeta is solved so that a head-on collision rebounds with exactly
/// `restitution` (dampingRatioFor).
struct HertzSpringDashpot {
    double effectiveModulus = 0.0;  ///< E* [Pa]
    double dampingRatio = 0.0;      ///< zeta [-], from the restitution (dampingRatioFor)
    double density = 0.0;           ///< rho [kg/m^3], for the pair's m*

    /// From E [Pa], nu [-], e in (0, 1] and rho [kg/m^3] (solves for zeta: dampingRatioFor).
    static HertzSpringDashpot of(double youngModulus, double poissonRatio, double restitution, double density) {
        return withDampingRatio(youngModulus, poissonRatio, dampingRatioFor(restitution), density);
    }
    /// From E, nu, zeta already solved (dampingRatioFor) and rho.
    static HertzSpringDashpot withDampingRatio(double youngModulus, double poissonRatio, double dampingRatio, double density) {
        return {youngModulus / (2.0 * (1.0 - poissonRatio * poissonRatio)), dampingRatio, density};
    }

    /// Per pair: column 0 the stiffness (4/3) E* sqrt(R*) [N/m^1.5], column 1 the damping
    /// zeta sqrt((4/3) E* sqrt(R*) m*) [N s/m^1.25].
    static constexpr int constantColumns = 2;
    using Constants = std::array<double, constantColumns>;
    Constants constants(double radiusI, double radiusJ) const {
        double const stiffness = 4.0 / 3.0 * effectiveModulus * std::sqrt(reducedRadius(radiusI, radiusJ));
        return {stiffness, dampingRatio * std::sqrt(stiffness * effectiveMass(density, radiusI, radiusJ))};
    }
    /// m* = m_i m_j / (m_i + m_j) of two spheres of density rho [kg].
    static double effectiveMass(double density, double radiusI, double radiusJ) {
        double const ci = radiusI * radiusI * radiusI, cj = radiusJ * radiusJ * radiusJ;
        return 4.0 / 3.0 * std::numbers::pi * density * ci * cj / (ci + cj);
    }

    /// On one pair (double) or on lanes of pairs (lanes::Real), the same arithmetic: h the
    /// overlap (>= 0), dg/dt the separation rate, c the pair's constants.
    template <class T>
    T operator()(T overlap, T separationRate, std::array<T, constantColumns> const& c) const {
        T const root = lanes::sqrt(overlap);  // h^(1/2)
        return lanes::max(c[0] * overlap * root - c[1] * lanes::sqrt(root) * separationRate, T{} + 0.0);
    }

    /// The normal stiffness df/dh = 2 E* sqrt(R* h) at overlap h [N/m]: the time step's limit
    /// is taken at the largest expected overlap.
    double tangentStiffness(double radiusI, double radiusJ, double overlap) const {
        return 2.0 * effectiveModulus * std::sqrt(reducedRadius(radiusI, radiusJ) * overlap);
    }
    /// The dashpot's coefficient at overlap h, zeta sqrt((4/3) E* sqrt(R*) m*) h^(1/4) [N s/m].
    double dampingAt(double radiusI, double radiusJ, double overlap) const {
        return constants(radiusI, radiusJ)[1] * std::sqrt(std::sqrt(overlap));
    }

    /// The restitution coefficient of a head-on collision under damping ratio zeta, with the
    /// force clamped at zero: in units where the equation of the overlap is u'' = -u^(3/2) -
    /// zeta u^(1/4) u' (scaled from m* h'' = -f_contact; the impact speed scales out), from u = 0,
    /// u' = 1 until the grains part. Fourth-order Runge-Kutta; h^(1/4) is taken at |u|.
    static double restitutionFor(double zeta) {
        double const step = 2e-4;
        auto const acceleration = [zeta](double u, double v) {
            double const a = std::abs(u);
            double const force = a * std::sqrt(a) + zeta * std::sqrt(std::sqrt(a)) * v;
            return force > 0.0 ? -force : 0.0;  // clamped: no pull
        };
        double u = 0.0, v = 1.0;
        for (int n = 0; n < 10000000; ++n) {
            double const k1u = v, k1v = acceleration(u, v);
            double const k2u = v + 0.5 * step * k1v, k2v = acceleration(u + 0.5 * step * k1u, v + 0.5 * step * k1v);
            double const k3u = v + 0.5 * step * k2v, k3v = acceleration(u + 0.5 * step * k2u, v + 0.5 * step * k2v);
            double const k4u = v + step * k3v, k4v = acceleration(u + step * k3u, v + step * k3v);
            u += step / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
            v += step / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            if (v < 0.0 && (u <= 0.0 || acceleration(u, v) == 0.0)) return -v;  // apart, or the force is gone
            if (v >= 0.0 && u <= 0.0 && n > 0) return 0.0;                       // stopped in contact
        }
        return 0.0;
    }

    /// zeta such that restitutionFor(zeta) = e, by bisection (e decreases as zeta grows); 0 for e = 1.
    static double dampingRatioFor(double restitution) {
        if (restitution >= 1.0) return 0.0;
        double low = 0.0, high = 1.0;
        while (restitutionFor(high) > restitution) high *= 2.0;
        for (int n = 0; n < 48 && high - low > 1e-12 * high; ++n) {
            double const mid = 0.5 * (low + high);
            (restitutionFor(mid) > restitution ? low : high) = mid;
        }
        return 0.5 * (low + high);
    }
};

}  // namespace dem::contact
