#pragma once
/// \file Gravity.hpp

#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace dem::boundary {

/// Uniform gravity on the mobile grains. Down an incline of angle alpha the flow runs along +x:
/// g = |g| (sin alpha, 0, -cos alpha)  (docs/user/case-format.md, constant/gravity).
struct Gravity {
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< [m/s^2]

    static Gravity inclined(double magnitude, double inclinationDegrees) {
        double const a = inclinationDegrees * std::numbers::pi / 180.0;
        return {magnitude * Eigen::Vector3d(std::sin(a), 0.0, -std::cos(a))};
    }

    /// F_i += m_i g for every grain that is not fixed.
    void apply(ParticleArrays& p) const {
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] == 0) p.force.col(i) += p.mass[i] * acceleration;
        }
    }
};

}  // namespace dem::boundary
