#pragma once
/// \file CoulombSpringDashpot.hpp

#include <Eigen/Core>

#include <cmath>

namespace dem::contact {

/// Tangential spring-dashpot with the Coulomb cap (paper eq. 2, physics.md section 3):
///   delta_t is kept in the current tangent plane (projected, magnitude kept), then
///   delta_t += v_t dt;  f_t* = -k_t delta_t - gamma_t v_t  [N];
///   if |f_t*| > mu f_contact:  f_t = mu f_contact f_t*/|f_t*|  and the spring is reset to
///   delta_t = -(f_t + gamma_t v_t) / k_t  (the reset that keeps f_t* = f_t on the cap).
/// The cap uses the repulsive contact force only, never the capillary pull (physics.md section 3).
struct CoulombSpringDashpot {
    double stiffness = 0.0;  ///< k_t [N/m]
    double damping = 0.0;    ///< gamma_t [N s/m]
    double friction = 0.0;   ///< mu [-]

    Eigen::Vector3d operator()(Eigen::Vector3d const& normal, Eigen::Vector3d const& tangentialVelocity,
                               double contactForce, double dt, Eigen::Vector3d& spring) const {
        // Rotate the spring into the current tangent plane, keeping its length.
        double const length2 = spring.squaredNorm();
        if (length2 > 0.0) {
            spring -= spring.dot(normal) * normal;
            double const projected2 = spring.squaredNorm();
            if (projected2 > 0.0) spring *= std::sqrt(length2 / projected2);
        }
        spring += dt * tangentialVelocity;
        Eigen::Vector3d force = -stiffness * spring - damping * tangentialVelocity;
        double const cap = friction * contactForce;
        double const magnitude2 = force.squaredNorm();
        if (magnitude2 > cap * cap) {
            force *= cap / std::sqrt(magnitude2);
            if (stiffness > 0.0) spring = -(force + damping * tangentialVelocity) / stiffness;
            else spring.setZero();  // a pure dashpot keeps no stretch
        }
        return force;
    }
};

}  // namespace dem::contact
