#pragma once
/// \file PairState.hpp
/// What a pair remembers from one step to the next: the tangential (Coulomb) spring and the liquid
/// bridge. This is the contact history of a restart (contacts.vtp: tangentialSpring, bridge).

#include <Eigen/Core>

#include <cstdint>

namespace dem::contact {

struct PairState {
    Eigen::Vector3d tangentialSpring = Eigen::Vector3d::Zero();  ///< stretch delta_t [m]
    std::uint8_t bridge = 0;   ///< 1 while a liquid bridge joins the pair
    std::uint8_t contact = 0;  ///< 1 when the grains overlapped at the last evaluation

    /// True when the pair carries something a restart must restore.
    bool active() const { return bridge != 0 || contact != 0; }
};

}  // namespace dem::contact
