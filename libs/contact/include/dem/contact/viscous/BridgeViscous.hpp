#pragma once
/// \file BridgeViscous.hpp

#include <algorithm>
#include <numbers>

namespace dem::contact {

/// Viscous force of the liquid bridge (paper eq. 6, sign of physics.md section 3), acting only
/// while a bridge joins the pair:
///   f_v = -c(g) dg/dt,  c(g) = (3/2) pi R^2 eta / (max(g, 0) + delta_0),  R = sqrt(R_i R_j)  [N]
/// It always opposes the relative normal motion; delta_0 (roughness) removes the 1/g singularity.
struct BridgeViscous {
    double viscosity = 0.0;  ///< eta [Pa s]
    double roughness = 0.0;  ///< delta_0 [m]

    /// c(g) [N s/m].
    double coefficient(double gap, double radiusI, double radiusJ) const {
        return 1.5 * std::numbers::pi * radiusI * radiusJ * viscosity / (std::max(gap, 0.0) + roughness);
    }

    double operator()(double gap, double separationRate, double radiusI, double radiusJ) const {
        return -coefficient(gap, radiusI, radiusJ) * separationRate;
    }
};

}  // namespace dem::contact
