#pragma once
/// \file OnePairLoop.hpp
/// The reference pair loop of the tests (tests/neighbour/PairLoopOracleTest.cpp).

#include "dem/pairloop/BatchedRows.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace dem::pairloop::reference {

using neighbour::PairLoopStatistics;


/// The reference pair loop: one pair at a time through the law's one-pair operator() (a bridged
/// pair that is apart does the bridge's work only, by the law's branch), the plain sums of a
/// single pass. The tests run it against the batched loop (BatchedRows.hpp) and the brute-force
/// oracle; no step uses it.
template <class Law>
PairLoopStatistics pairRowsOnePass(Law const& law, detail::Rows const& r, typename Law::PairConstants const* constants) {
    auto& [list, p, image, velocity, angularVelocity, dt, record, rowBegin, rowEnd, directEnd, spillForce, spillTorque, _] = r;
    PairLoopStatistics stats;
    auto const* const offsets = list.offsets().data();
    auto const* const partners = list.neighbours().data();
    auto* const states = list.states().data();
    double const* const x = p.position.data();
    double const* const radius = p.radius.data();
    double* const force = p.force.data();
    double* const torque = p.torque.data();
    for (Index i = rowBegin; i < rowEnd; ++i) {
        auto const begin = offsets[i], end = offsets[i + 1];
        if (begin == end) continue;
        double const xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
        double const ri = radius[i];
        Eigen::Vector3d forceI = Eigen::Vector3d::Zero();
        Eigen::Vector3d torqueI = Eigen::Vector3d::Zero();
        for (auto k = begin; k < end; ++k) {
            Index const j = partners[k];
            auto& state = states[k];
            double const rj = radius[j];
            detail::Separation const d = detail::separation(x, j, xi, yi, zi, image);
            double const touching = ri + rj;
            if (!detail::interacting(law, state, d.squared, touching)) continue;
            double const distance = std::sqrt(d.squared);
            double const inverse = 1.0 / distance;
            contact::PairGeometry const geometry{Eigen::Vector3d(d.x, d.y, d.z) * inverse, distance - touching, ri, rj};
            auto const kinematics = contact::pairKinematics(geometry, velocity.col(i), velocity.col(j),
                                                            angularVelocity.col(i), angularVelocity.col(j));
            contact::PairForce const f = [&] {
                if constexpr (Law::hasRolling) {
                    auto& rolling = list.rollingTorques()[static_cast<std::size_t>(k)];
                    if (constants != nullptr) return law(geometry, kinematics, state, rolling, dt, constants[k]);
                    return law(geometry, kinematics, state, rolling, dt);
                } else {
                    if constexpr (Law::constantColumns > 0) {
                        if (constants != nullptr) return law(geometry, kinematics, state, dt, constants[k]);
                    }
                    return law(geometry, kinematics, state, dt);
                }
            }();
            Eigen::Vector3d const fij = f.normal * geometry.normal + f.tangential;
            Eigen::Vector3d const turn = geometry.normal.cross(f.tangential);  // tau_i = -a_i n x f_t
            forceI += fij;
            torqueI -= geometry.armI() * turn;
            torqueI += f.rollingTorque;  // M on i, -M on j (zero without rolling resistance)
            double const armJ = geometry.armJ();
            double* const fj = j < directEnd ? force + 3 * j : spillForce + 3 * (j - directEnd);
            double* const tj = j < directEnd ? torque + 3 * j : spillTorque + 3 * (j - directEnd);
            fj[0] -= fij.x();
            fj[1] -= fij.y();
            fj[2] -= fij.z();
            tj[0] -= armJ * turn.x() + f.rollingTorque.x();
            tj[1] -= armJ * turn.y() + f.rollingTorque.y();
            tj[2] -= armJ * turn.z() + f.rollingTorque.z();
            if (geometry.gap < 0.0) stats.addOverlap(-geometry.gap, std::min(ri, rj), i, j);
            if (record != nullptr) {
                record->normalForce[static_cast<std::size_t>(k)] = f.normal;
                record->tangentialForce[static_cast<std::size_t>(k)] = f.tangential;
            }
        }
        force[3 * i] += forceI.x();
        force[3 * i + 1] += forceI.y();
        force[3 * i + 2] += forceI.z();
        torque[3 * i] += torqueI.x();
        torque[3 * i + 1] += torqueI.y();
        torque[3 * i + 2] += torqueI.z();
    }
    return stats;
}

}  // namespace dem::pairloop::reference
