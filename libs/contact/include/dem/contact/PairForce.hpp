#pragma once
/// \file PairForce.hpp

#include <Eigen/Core>

namespace dem::contact {

/// The force of one pair on grain i (grain j gets the opposite):
/// F_i = normal * n + tangential;  torques tau_i = (-a_i n) x f_t + M, tau_j = (-a_j n) x f_t - M,
/// M the rolling torque (zero without rolling resistance).
struct PairForce {
    double normal = 0.0;         ///< F_n = f_contact + f_c + f_v along +n [N], > 0 repulsive
    double contactForce = 0.0;   ///< f_contact >= 0, the repulsive part that caps friction [N]
    Eigen::Vector3d tangential = Eigen::Vector3d::Zero();  ///< f_t [N]
    Eigen::Vector3d rollingTorque = Eigen::Vector3d::Zero();  ///< M, the rolling torque on i [N m]
};

}  // namespace dem::contact
