#pragma once
/// \file BridgeViscous.hpp

#include "dem/simd/Lanes.hpp"

#include <algorithm>
#include <numbers>

namespace dem::contact {

/// Viscous force of the liquid bridge (paper eq. 6, sign of docs/physics.md section 3), acting only
/// while a bridge joins the pair:
///   f_v = -c(g) dg/dt,  c(g) = (3/2) pi R^2 eta / (max(g, 0) + delta_0),  R = sqrt(R_i R_j)  [N]
/// It always opposes the relative normal motion; delta_0 (roughness) removes the 1/g singularity.
struct BridgeViscous {
    double viscosity = 0.0;  ///< eta [Pa s]
    double roughness = 0.0;  ///< delta_0 [m]

    /// c(g) [N s/m], on one pair (double) or on lanes of pairs (lanes::Real), the same arithmetic.
    template <class T>
    T coefficient(T gap, T radiusI, T radiusJ) const {
        return 1.5 * std::numbers::pi * radiusI * radiusJ * viscosity / (lanes::max(gap, T{} + 0.0) + roughness);
    }

    template <class T>
    T operator()(T gap, T separationRate, T radiusI, T radiusJ) const {
        return -coefficient(gap, radiusI, radiusJ) * separationRate;
    }
};

}  // namespace dem::contact
