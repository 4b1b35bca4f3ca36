#pragma once
/// \file IntegratorArrays.hpp
/// The arrays the integrator's vector passes read and write (IntegratorAvx512.hpp,
/// IntegratorAvx2.hpp).

#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <cstdint>

namespace dem::simd {

/// The arrays the lanes' passes read and write (vs, ws: the predicted damping velocities, or
/// null where they are the grains' own).
struct GrainArrays {
    double *x, *v, *w, *f, *t, *vs, *ws;
    double const *m, *im, *ii;
    std::uint8_t const* fixed;
    static GrainArrays of(ParticleArrays& p, Eigen::Matrix3Xd& velocity, Eigen::Matrix3Xd& angularVelocity, bool predict) {
        return {p.position.data(),  p.velocity.data(),  p.angularVelocity.data(), p.force.data(),
                p.torque.data(),    predict ? velocity.data() : nullptr,            predict ? angularVelocity.data() : nullptr,
                p.mass.data(),      p.invMass.data(),   p.invInertia.data(),       p.fixed.data()};
    }
};

}  // namespace dem::simd
