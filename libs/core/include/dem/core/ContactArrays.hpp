#pragma once
/// \file ContactArrays.hpp
/// The pair data that goes to and comes from contacts.vtp: one entry per interacting pair (in
/// contact or joined by a liquid bridge). Its tangential spring and bridge flag are the restart
/// state of the contact law (docs/user/case-format.md, "contacts.vtp").

#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace dem {

struct ContactArrays {
    std::vector<std::array<GrainId, 2>> ids;  ///< the two grain ids
    Eigen::VectorXd normalForce;              ///< total normal force, > 0 compressive [N]
    Eigen::Matrix3Xd tangentialForce;         ///< [N]
    Eigen::Matrix3Xd tangentialSpring;        ///< Coulomb spring stretch [m]
    std::vector<std::uint8_t> bridge;         ///< 1 where a liquid bridge joins the pair
    /// The rolling torque on the first grain (a law with rolling resistance, `rolling` true:
    /// contacts.vtp's optional rollingTorque); zero elsewhere [N m].
    Eigen::Matrix3Xd rollingTorque;
    bool rolling = false;

    Index size() const { return static_cast<Index>(ids.size()); }
    bool empty() const { return ids.empty(); }
    void resize(Index n);
    void clear() { resize(0); }
};

}  // namespace dem
