#pragma once
/// \file BackgroundDrag.hpp
/// The background drag of the sample preparation, F_i = -m_i v_i / dragTime on every mobile grain:
/// a numerical aid (not part of the material) that drains the kinetic energy of the packing's
/// slow collective modes, which the contact dashpots hardly damp (a dashpot in series with its
/// spring damps a mode at a rate ~ gamma_n omega^2 / k_n). A static packing feels no drag, so the
/// state it helps reach is a static state of the real material.

#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

namespace dem::boundary {

/// F_i -= m_i v_i / dragTime for every mobile grain (nothing when dragTime <= 0).
inline void applyBackgroundDrag(ParticleArrays& p, Eigen::Matrix3Xd const& velocity, double dragTime) {
    if (!(dragTime > 0.0)) return;
    double const rate = 1.0 / dragTime;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] == 0) p.force.col(i) -= (p.mass[i] * rate) * velocity.col(i);
    }
}

}  // namespace dem::boundary
