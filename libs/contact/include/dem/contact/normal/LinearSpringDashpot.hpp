#pragma once
/// \file LinearSpringDashpot.hpp

#include <algorithm>

namespace dem::contact {

/// Normal contact force of the paper's Signorini model, clamped at zero (physics.md "Decisions"):
/// f_contact = max(0, k_n h - gamma_n dg/dt)  [N], acting only while h > 0  (paper section 2.1).
struct LinearSpringDashpot {
    double stiffness = 0.0;  ///< k_n [N/m]
    double damping = 0.0;    ///< gamma_n [N s/m]

    double operator()(double overlap, double separationRate) const {
        return std::max(0.0, stiffness * overlap - damping * separationRate);
    }
};

}  // namespace dem::contact
