#pragma once
/// \file WillettCapillary.hpp

#include "dem/simd/Lanes.hpp"

#include <array>
#include <cmath>

namespace dem::contact {

/// Capillary force of a pendular liquid bridge in the closed form of Willett, Adams, Johnson and
/// Seville (Langmuir 16, 9396, 2000, their eq. 6 with the Derjaguin radius for unequal spheres),
/// with Lian's rupture distance (Lian, Thornton and Adams, J. Colloid Interface Sci. 161, 1993),
/// acting only while a bridge joins the pair (docs/physics.md 3.3):
///   f_c = -kappa R                                  for g <= 0
///   f_c = -kappa R / (1 + 1.05 s + 2.5 s^2),  s = g sqrt(R / V_b)   for 0 < g <= d_rupt    [N]
///   R = 2 R_i R_j / (R_i + R_j) (the harmonic mean radius),  kappa = 2 pi gamma cos(theta),
///   d_rupt = (1 + theta/2) V_b^(1/3).
/// The bridge forms at contact, breaks beyond d_rupt, as RichefeuCapillary's.
struct WillettCapillary {
    double kappa = 0.0;            ///< 2 pi gamma_s cos(theta), or sigma_c <d> [N/m]
    double bridgeVolume = 0.0;     ///< V_b [m^3]
    double ruptureDistance = 0.0;  ///< d_rupt [m]

    double reach() const { return ruptureDistance; }

    static double harmonicRadius(double radiusI, double radiusJ) { return 2.0 * radiusI * radiusJ / (radiusI + radiusJ); }

    /// Per pair: column 0 the pull at contact kappa R [N], column 1 sqrt(R / V_b) [1/m].
    static constexpr int constantColumns = 2;
    using Constants = std::array<double, constantColumns>;
    Constants constants(double radiusI, double radiusJ) const {
        double const radius = harmonicRadius(radiusI, radiusJ);
        return {kappa * radius, std::sqrt(radius / bridgeVolume)};
    }

    /// The capillary force (<= 0, attractive) at gap g on a bridged pair, on one pair (double) or
    /// on lanes of pairs (lanes::Real): the same arithmetic.
    template <class T>
    T operator()(T gap, std::array<T, constantColumns> const& c) const {
        T const s = lanes::max(gap, T{} + 0.0) * c[1];
        return -c[0] / (1.0 + s * (1.05 + 2.5 * s));
    }
    double operator()(double gap, double radiusI, double radiusJ) const { return (*this)(gap, constants(radiusI, radiusJ)); }
};

}  // namespace dem::contact
