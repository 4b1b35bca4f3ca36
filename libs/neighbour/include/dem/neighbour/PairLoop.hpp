#pragma once
/// \file PairLoop.hpp
/// The one pair loop: every listed pair, its nearest image, the law, Newton's third law.
/// Instantiated once per compiled contact law; no virtual call or allocation inside.

#include "dem/contact/PairForce.hpp"
#include "dem/contact/PairGeometry.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/neighbour/VerletList.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dem::neighbour {

/// What one force evaluation saw, for the progress line and the failure checks.
struct PairLoopStatistics {
    double largestOverlap = 0.0;      ///< max h over the pairs in contact [m]
    double largestOverlapRatio = 0.0; ///< max h / min(R_i, R_j)
    Index overlapI = -1;              ///< the pair with the largest ratio (indices)
    Index overlapJ = -1;
};

/// Per-pair forces of one evaluation, kept only when an output asks for them (a write step).
struct PairForceRecord {
    std::vector<double> normalForce;              ///< F_n per list entry [N]
    std::vector<Eigen::Vector3d> tangentialForce; ///< f_t per list entry [N]
};

/// Add the pair forces and torques of `law` to p.force and p.torque, using the velocities
/// `velocity` and `angularVelocity` in the dashpots (the predicted or the lagged ones), and update
/// every pair's state. With a record, also keep every listed pair's force.
template <class Law>
PairLoopStatistics computePairForces(Law const& law, VerletList& list, ParticleArrays& p, Box const& box,
                                     Eigen::Matrix3Xd const& velocity, Eigen::Matrix3Xd const& angularVelocity,
                                     double dt, PairForceRecord* record = nullptr) {
    PairLoopStatistics stats;
    auto const& offsets = list.offsets();
    auto const& partners = list.neighbours();
    auto& states = list.states();
    if (record != nullptr) {
        record->normalForce.assign(partners.size(), 0.0);
        record->tangentialForce.assign(partners.size(), Eigen::Vector3d::Zero());
    }
    double const reach = law.reach();
    Index const n = p.size();
    for (Index i = 0; i < n; ++i) {
        Eigen::Vector3d const xi = p.position.col(i);
        double const ri = p.radius[i];
        Eigen::Vector3d forceI = Eigen::Vector3d::Zero();
        Eigen::Vector3d torqueI = Eigen::Vector3d::Zero();
        auto const end = offsets[static_cast<std::size_t>(i) + 1];
        for (auto k = offsets[static_cast<std::size_t>(i)]; k < end; ++k) {
            Index const j = partners[static_cast<std::size_t>(k)];
            auto& state = states[static_cast<std::size_t>(k)];
            double const rj = p.radius[j];
            Eigen::Vector3d const separation = box.minimumImage(xi - p.position.col(j));
            double const distance2 = separation.squaredNorm();
            double const touching = ri + rj;
            // Early exit without a square root: apart, and no bridge that could still hold them.
            double const range = (Law::hasCohesion && state.bridge != 0) ? touching + reach : touching;
            if (distance2 > range * range) {
                if (state.active()) Law::release(state);
                continue;
            }
            double const distance = std::sqrt(distance2);
            contact::PairGeometry const geometry{separation / distance, distance - touching, ri, rj};
            auto const kinematics = contact::pairKinematics(geometry, velocity.col(i), velocity.col(j),
                                                            angularVelocity.col(i), angularVelocity.col(j));
            contact::PairForce const f = law(geometry, kinematics, state, dt);
            Eigen::Vector3d const force = f.normal * geometry.normal + f.tangential;
            Eigen::Vector3d const turn = geometry.normal.cross(f.tangential);  // tau_i = -a_i n x f_t
            forceI += force;
            torqueI -= geometry.armI() * turn;
            p.force.col(j) -= force;
            p.torque.col(j) -= geometry.armJ() * turn;
            if (geometry.gap < 0.0) {
                double const ratio = -geometry.gap / std::min(ri, rj);
                if (ratio > stats.largestOverlapRatio) {
                    stats.largestOverlapRatio = ratio;
                    stats.overlapI = i;
                    stats.overlapJ = j;
                }
                stats.largestOverlap = std::max(stats.largestOverlap, -geometry.gap);
            }
            if (record != nullptr) {
                record->normalForce[static_cast<std::size_t>(k)] = f.normal;
                record->tangentialForce[static_cast<std::size_t>(k)] = f.tangential;
            }
        }
        p.force.col(i) += forceI;
        p.torque.col(i) += torqueI;
    }
    return stats;
}

}  // namespace dem::neighbour

namespace dem::neighbour {

/// The interacting pairs (in contact or bridged) of the list, with their forces from a record,
/// as contacts.vtp holds them.
inline ContactArrays activePairs(VerletList const& list, ParticleArrays const& p, PairForceRecord const* record) {
    ContactArrays out;
    auto const& offsets = list.offsets();
    auto const& partners = list.neighbours();
    auto const& states = list.states();
    Index count = 0;
    for (auto const& s : states) count += s.active() ? 1 : 0;
    out.resize(count);
    Index c = 0;
    for (Index i = 0; i + 1 < static_cast<Index>(offsets.size()); ++i) {
        for (auto k = offsets[static_cast<std::size_t>(i)]; k < offsets[static_cast<std::size_t>(i) + 1]; ++k) {
            auto const& s = states[static_cast<std::size_t>(k)];
            if (!s.active()) continue;
            auto const j = partners[static_cast<std::size_t>(k)];
            out.ids[static_cast<std::size_t>(c)] = {p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]};
            out.tangentialSpring.col(c) = s.tangentialSpring;
            out.bridge[static_cast<std::size_t>(c)] = s.bridge;
            if (record != nullptr) {
                out.normalForce[c] = record->normalForce[static_cast<std::size_t>(k)];
                out.tangentialForce.col(c) = record->tangentialForce[static_cast<std::size_t>(k)];
            }
            ++c;
        }
    }
    return out;
}

}  // namespace dem::neighbour
