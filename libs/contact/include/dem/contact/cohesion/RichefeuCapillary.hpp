#pragma once
/// \file RichefeuCapillary.hpp

#include "dem/simd/Lanes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dem::contact {

/// Capillary cohesion of a pendular liquid bridge (paper eqs. 3-5; Richefeu et al., PRE 73,
/// 051304, 2006), acting only while a bridge joins the pair:
///   f_c = -kappa R                  for g <= 0
///   f_c = -kappa R exp(-g / lambda)  for 0 < g <= d_rupt        [N]
///   R = sqrt(R_i R_j),  lambda = c h(r) sqrt(V_b / R'),  R' = 2 R_i R_j / (R_i + R_j),
///   r = max(R_i/R_j, R_j/R_i),  h(r) = r^(-1/2),  d_rupt = (1 + theta/2) V_b^(1/3)  (eq. 4).
/// The bridge forms at contact (g <= 0), breaks when g > d_rupt and forms again at the next contact.
struct RichefeuCapillary {
    double kappa = 0.0;              ///< 2 pi gamma_s cos(theta), or sigma_c <d> [N/m]
    double bridgeVolume = 0.0;       ///< V_b [m^3]
    double lambdaFactor = 0.9;       ///< c in eq. 5 [-]
    double ruptureDistance = 0.0;    ///< d_rupt [m]

    /// d_rupt = (1 + theta/2) V_b^(1/3), theta in radians (eq. 4).
    static double ruptureDistanceOf(double bridgeVolume, double contactAngleRadians) {
        return (1.0 + 0.5 * contactAngleRadians) * std::cbrt(bridgeVolume);
    }

    double reach() const { return ruptureDistance; }

    /// lambda = c r^(-1/2) sqrt(V_b / R') for radii R_i, R_j [m] (eq. 5).
    double decayLength(double radiusI, double radiusJ) const {
        double const reduced = 2.0 * radiusI * radiusJ / (radiusI + radiusJ);
        double const ratio = std::max(radiusI, radiusJ) / std::min(radiusI, radiusJ);
        return lambdaFactor * std::sqrt(bridgeVolume / (reduced * ratio));
    }

    /// What eq. 3 needs of a pair besides its gap, a function of the two radii only (symmetric in
    /// them, bit for bit): the pair loop computes it once per list build, so that a step pays no
    /// square root or division for it. Column 0: kappa sqrt(R_i R_j) [N]; column 1: 1 / lambda [1/m].
    static constexpr int constantColumns = 2;
    using Constants = std::array<double, constantColumns>;
    Constants constants(double radiusI, double radiusJ) const {
        return {kappa * std::sqrt(radiusI * radiusJ), 1.0 / decayLength(radiusI, radiusJ)};
    }
    /// The capillary force (<= 0, attractive) at gap g on a bridged pair (eq. 3).
    double operator()(double gap, Constants const& c) const {
        if (gap <= 0.0) return -c[0];  // in contact: no exponential to evaluate
        return -c[0] * std::exp(-gap * c[1]);
    }
    double operator()(double gap, double radiusI, double radiusJ) const { return (*this)(gap, constants(radiusI, radiusJ)); }
    /// The same on lanes of pairs (the batched pair loop): in contact exactly -kappa R, as
    /// operator(); apart, the exponential of all lanes at once (lanes::exp, within an ulp of
    /// std::exp, instead of a call of std::exp per lane). Lanes all in contact (every lane of the
    /// loop's contact batch) skip the exponential.
    lanes::Real operator()(lanes::Real gap, std::array<lanes::Real, constantColumns> const& c) const {
        auto const [pull, inverseDecay] = c;
        auto const apart = gap > 0.0;
        if (!lanes::any(apart)) return -pull;
        return -pull * lanes::select(apart, lanes::exp(-gap * inverseDecay), lanes::broadcast(1.0));
    }
};

}  // namespace dem::contact
