#pragma once
/// \file LinearSpringDashpot.hpp

#include "dem/simd/Lanes.hpp"

#include <algorithm>

namespace dem::contact {

/// Normal contact force of the paper's Signorini model, clamped at zero (docs/physics.md "Decisions"):
/// f_contact = max(0, k_n h - gamma_n dg/dt)  [N], acting only while h > 0  (paper section 2.1).
struct LinearSpringDashpot {
    double stiffness = 0.0;  ///< k_n [N/m]
    double damping = 0.0;    ///< gamma_n [N s/m]

    /// On one pair (double) or on lanes of pairs (lanes::Real), the same arithmetic.
    template <class T>
    T operator()(T overlap, T separationRate) const {
        return lanes::max(stiffness * overlap - damping * separationRate, T{} + 0.0);
    }
};

}  // namespace dem::contact
