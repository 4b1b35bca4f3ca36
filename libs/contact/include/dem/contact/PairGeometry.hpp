#pragma once
/// \file PairGeometry.hpp
/// The geometry and kinematics of one pair, under docs/physics.md section 3's convention:
/// r_ij = r_i - r_j (nearest image), n = r_ij / |r_ij| points from j to i,
/// gap g = |r_ij| - (R_i + R_j) (> 0 separated, < 0 overlapping), overlap h = max(0, -g).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dem::contact {

/// R* = R_i R_j / (R_i + R_j) [m], of one pair (double) or of lanes of pairs (lanes::Real).
template <class T>
T reducedRadius(T radiusI, T radiusJ) {
    return radiusI * radiusJ / (radiusI + radiusJ);
}

struct PairGeometry {
    Eigen::Vector3d normal;  ///< n, unit, from j to i
    double gap;              ///< g [m]
    double radiusI;          ///< R_i [m]
    double radiusJ;          ///< R_j [m]

    double overlap() const { return gap < 0.0 ? -gap : 0.0; }

    /// Lever arms to the common contact point, a = R - h/2, so that the pair's torques conserve
    /// angular momentum exactly (docs/physics.md section 3, "contact point").
    double armI() const { return radiusI - 0.5 * overlap(); }
    double armJ() const { return radiusJ - 0.5 * overlap(); }
};

/// Relative motion of the two surfaces at the contact point.
struct PairKinematics {
    double separationRate;                ///< dg/dt = (v_i - v_j) . n  [m/s], > 0 separating
    Eigen::Vector3d tangentialVelocity;   ///< v_t = v_rel - (v_rel . n) n  [m/s]
    Eigen::Vector3d relativeSpin = Eigen::Vector3d::Zero();  ///< w_i - w_j [rad/s] (rolling resistance)
};

/// v_rel = (v_i - v_j) - (a_i w_i + a_j w_j) x n; returns its normal rate and tangential part.
inline PairKinematics pairKinematics(PairGeometry const& g, Eigen::Vector3d const& vi, Eigen::Vector3d const& vj,
                                     Eigen::Vector3d const& wi, Eigen::Vector3d const& wj) {
    Eigen::Vector3d const dv = vi - vj;
    double const separationRate = dv.dot(g.normal);
    Eigen::Vector3d const spin = (g.armI() * wi + g.armJ() * wj).cross(g.normal);
    Eigen::Vector3d const relative = dv - spin;
    return {separationRate, relative - relative.dot(g.normal) * g.normal, wi - wj};
}

}  // namespace dem::contact
