#pragma once
/// \file CollisionTime.hpp
/// Analytic binary collision of the linear spring-dashpot and the explicit time-step limits of
/// docs/physics.md sections 4.1 and 6.1, for one pair of effective mass m_eff.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dem::contact {

/// Head-on collision with f = max(0, k_n h - gamma_n dh/dt) (force clamped at zero).
/// omega0 = sqrt(k_n/m), beta = gamma_n/(2m), omega = sqrt(omega0^2 - beta^2);
/// unclamped: t_c = pi/omega, e = exp(-beta t_c);
/// clamped (contact ends when the force reaches zero; Schwager & Poeschel 2007):
///   t_c' = [pi - atan2(2 beta omega, omega^2 - beta^2)] / omega,
///   e'   = exp(-beta t_c') [-cos(omega t_c') + (beta/omega) sin(omega t_c')].
struct LinearCollision {
    double omega0;          ///< [rad/s]
    double beta;            ///< [1/s]
    double omega;           ///< [rad/s]
    double contactTime;     ///< t_c, unclamped [s]
    double restitution;     ///< e, unclamped
    double contactTimeClamped;   ///< t_c' [s]
    double restitutionClamped;   ///< e'

    static LinearCollision of(double stiffness, double damping, double effectiveMass) {
        LinearCollision c{};
        c.omega0 = std::sqrt(stiffness / effectiveMass);
        c.beta = damping / (2.0 * effectiveMass);
        double const w2 = c.omega0 * c.omega0 - c.beta * c.beta;
        if (w2 <= 0.0) {  // overdamped: the grains never bounce
            double const nan = std::numeric_limits<double>::quiet_NaN();
            c.omega = nan;
            c.contactTime = c.contactTimeClamped = nan;
            c.restitution = c.restitutionClamped = 0.0;
            return c;
        }
        c.omega = std::sqrt(w2);
        c.contactTime = std::numbers::pi / c.omega;
        c.restitution = std::exp(-c.beta * c.contactTime);
        double const w = c.omega, b = c.beta;
        c.contactTimeClamped = (std::numbers::pi - std::atan2(2.0 * b * w, w * w - b * b)) / w;
        double const t = c.contactTimeClamped;
        c.restitutionClamped = std::exp(-b * t) * (-std::cos(w * t) + (b / w) * std::sin(w * t));
        return c;
    }
};

/// Explicit stability limits of docs/physics.md section 6.1 for one pair [s].
struct StabilityLimits {
    double undampedSpring;     ///< 2/omega0
    double dampedNormal;       ///< (2/omega0)(sqrt(1 + zeta^2) - zeta), zeta = beta/omega0
    double normalDashpot;      ///< 2 m_eff / gamma_n
    double tangential;         ///< same form for k_t, gamma_t and m_t = (2/7) m_eff (rotation on)
    double lubrication;        ///< 2 m_eff / c0, c0 = (3/2) pi R_i R_j eta / delta_0 (inf if dry)

    double binding() const { return std::min({undampedSpring, dampedNormal, normalDashpot, tangential, lubrication}); }

    static double springDashpotLimit(double stiffness, double damping, double mass) {
        double const omega0 = std::sqrt(stiffness / mass);
        double const zeta = damping / (2.0 * std::sqrt(stiffness * mass));
        return 2.0 / omega0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
    }

    static StabilityLimits of(double kn, double gammaN, double kt, double gammaT, double effectiveMass,
                              double lubricationAtContact) {
        StabilityLimits s{};
        double const inf = std::numeric_limits<double>::infinity();
        s.undampedSpring = 2.0 / std::sqrt(kn / effectiveMass);
        s.dampedNormal = springDashpotLimit(kn, gammaN, effectiveMass);
        s.normalDashpot = gammaN > 0.0 ? 2.0 * effectiveMass / gammaN : inf;
        double const tangentialMass = 2.0 / 7.0 * effectiveMass;
        s.tangential = kt > 0.0 ? springDashpotLimit(kt, gammaT, tangentialMass)
                                : (gammaT > 0.0 ? 2.0 * tangentialMass / gammaT : inf);
        s.lubrication = lubricationAtContact > 0.0 ? 2.0 * effectiveMass / lubricationAtContact : inf;
        return s;
    }
};

}  // namespace dem::contact
