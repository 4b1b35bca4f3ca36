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

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dem::neighbour {

/// Per-pair forces of one evaluation, kept only when an output asks for them (a write step).
struct PairForceRecord {
    std::vector<double> normalForce;              ///< F_n per list entry [N]
    std::vector<Eigen::Vector3d> tangentialForce; ///< f_t per list entry [N]
};

namespace detail {

/// Nearest image of r_i - r_j for positions wrapped into [0, L): at most one period off, so a
/// compare and a subtraction replace the division and rounding of Box::minimumImage.
struct NearestImage {
    double periodX, periodY, halfX, halfY;
    bool px, py;
    explicit NearestImage(Box const& b)
        : periodX(b.periodX), periodY(b.periodY), halfX(0.5 * b.periodX), halfY(0.5 * b.periodY), px(b.periodicX()),
          py(b.periodicY()) {}
    void apply(double& dx, double& dy) const {
        if (px) {
            if (dx > halfX) dx -= periodX;
            else if (dx < -halfX) dx += periodX;
        }
        if (py) {
            if (dy > halfY) dy -= periodY;
            else if (dy < -halfY) dy += periodY;
        }
    }
};

/// Rows [rowBegin, rowEnd) of the pair loop. Forces on partners j < directEnd go straight to
/// p.force and p.torque; those on j >= directEnd (rows of a later thread) go to the spill
/// arrays, indexed from directEnd, which the caller adds in afterwards in a fixed order.
template <class Law>
PairLoopStatistics pairRows(Law const& law, VerletList& list, ParticleArrays& p, NearestImage const& image,
                            Eigen::Matrix3Xd const& velocity, Eigen::Matrix3Xd const& angularVelocity, double dt,
                            PairForceRecord* record, Index rowBegin, Index rowEnd, Index directEnd, double* spillForce,
                            double* spillTorque, typename Law::PairConstants const* constants) {
    PairLoopStatistics stats;
    auto const* const offsets = list.offsets().data();
    auto const* const partners = list.neighbours().data();
    auto* const states = list.states().data();
    double const* const x = p.position.data();
    double const* const radius = p.radius.data();
    double* const force = p.force.data();
    double* const torque = p.torque.data();
    double const reach = law.reach();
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
            double dx = xi - x[3 * j], dy = yi - x[3 * j + 1];
            double const dz = zi - x[3 * j + 2];
            image.apply(dx, dy);
            double const distance2 = dx * dx + dy * dy + dz * dz;
            double const touching = ri + rj;
            // Early exit without a square root: apart, and no bridge that could still hold them.
            double range = touching;
            if constexpr (Law::hasCohesion) {
                if (state.bridge != 0) range += reach;
            }
            if (distance2 > range * range) {
                if (state.active()) Law::release(state);
                continue;
            }
            double const distance = std::sqrt(distance2);
            double const inverse = 1.0 / distance;
            Eigen::Vector3d const separation(dx, dy, dz);
            contact::PairGeometry const geometry{separation * inverse, distance - touching, ri, rj};
            auto const kinematics = contact::pairKinematics(geometry, velocity.col(i), velocity.col(j),
                                                            angularVelocity.col(i), angularVelocity.col(j));
            contact::PairForce const f = [&] {
                if constexpr (Law::hasCohesion) {
                    if (constants != nullptr) return law(geometry, kinematics, state, dt, constants[k]);
                }
                return law(geometry, kinematics, state, dt);
            }();
            Eigen::Vector3d const fij = f.normal * geometry.normal + f.tangential;
            Eigen::Vector3d const turn = geometry.normal.cross(f.tangential);  // tau_i = -a_i n x f_t
            forceI += fij;
            torqueI -= geometry.armI() * turn;
            double const armJ = geometry.armJ();
            double* const fj = j < directEnd ? force + 3 * j : spillForce + 3 * (j - directEnd);
            double* const tj = j < directEnd ? torque + 3 * j : spillTorque + 3 * (j - directEnd);
            fj[0] -= fij.x();
            fj[1] -= fij.y();
            fj[2] -= fij.z();
            tj[0] -= armJ * turn.x();
            tj[1] -= armJ * turn.y();
            tj[2] -= armJ * turn.z();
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
        force[3 * i] += forceI.x();
        force[3 * i + 1] += forceI.y();
        force[3 * i + 2] += forceI.z();
        torque[3 * i] += torqueI.x();
        torque[3 * i + 1] += torqueI.y();
        torque[3 * i + 2] += torqueI.z();
    }
    return stats;
}

}  // namespace detail

/// Add the pair forces and torques of `law` to p.force and p.torque, using the velocities
/// `velocity` and `angularVelocity` in the dashpots (the predicted or the lagged ones), and update
/// every pair's state. With a record, also keep every listed pair's force. `constants`, where
/// given, holds law.pairConstants(R_i, R_j) of every listed pair (fillPairConstants, after each
/// build): the same forces, without the square roots and divisions of the bridge's constants.
///
/// Threads (OpenMP): the rows are cut into one contiguous block per thread with about equal
/// numbers of pairs (VerletList::partition, fixed at each rebuild). A thread writes the forces on
/// its own rows' grains directly and those on later grains into its own spill arrays; the spills
/// are added in thread order after the loop. The result depends only on the thread count, never
/// on timing; on one thread there is no spill and the sums are those of a single pass.
template <class Law>
PairLoopStatistics computePairForces(Law const& law, VerletList& list, ParticleArrays& p, Box const& box,
                                     Eigen::Matrix3Xd const& velocity, Eigen::Matrix3Xd const& angularVelocity,
                                     double dt, PairForceRecord* record = nullptr,
                                     typename Law::PairConstants const* constants = nullptr) {
    if (record != nullptr) {
        record->normalForce.assign(list.pairCount(), 0.0);
        record->tangentialForce.assign(list.pairCount(), Eigen::Vector3d::Zero());
    }
    detail::NearestImage const image(box);
    Index const n = p.size();
    int const threads = list.threadCount();
    if (threads <= 1 || static_cast<Index>(list.offsets().size()) != n + 1) {
        return detail::pairRows(law, list, p, image, velocity, angularVelocity, dt, record, 0, n, n, nullptr, nullptr,
                                constants);
    }
    auto& blocks = list.partition();
#ifdef _OPENMP
#pragma omp parallel num_threads(threads)
#endif
    {
#ifdef _OPENMP
        int const t = omp_get_thread_num();
#else
        for (int t = 0; t < threads; ++t)
#endif
        {
            auto& b = blocks[static_cast<std::size_t>(t)];
            std::fill(b.spillForce.begin(), b.spillForce.end(), 0.0);
            std::fill(b.spillTorque.begin(), b.spillTorque.end(), 0.0);
            b.statistics =
                detail::pairRows(law, list, p, image, velocity, angularVelocity, dt, record, b.rowBegin, b.rowEnd, b.rowEnd,
                                 b.spillForce.data(), b.spillTorque.data(), constants);
        }
    }
    PairLoopStatistics stats;
    for (int t = 0; t < threads; ++t) {
        auto const& b = blocks[static_cast<std::size_t>(t)];
        stats.merge(b.statistics);
        double* const force = p.force.data() + 3 * b.rowEnd;
        double* const torque = p.torque.data() + 3 * b.rowEnd;
        for (std::size_t k = 0; k < b.spillForce.size(); ++k) {
            force[k] += b.spillForce[k];
            torque[k] += b.spillTorque[k];
        }
    }
    return stats;
}

/// law.pairConstants(R_i, R_j) of the listed pairs of rows [rowBegin, rowEnd) into `constants`
/// (sized to the list's pairs), for computePairForces until the next build.
template <class Law>
void fillPairConstants(Law const& law, VerletList const& list, ParticleArrays const& p,
                       std::vector<typename Law::PairConstants>& constants, Index rowBegin, Index rowEnd) {
    auto const& offsets = list.offsets();
    auto const& partners = list.neighbours();
    for (Index i = rowBegin; i < rowEnd; ++i) {
        for (auto k = offsets[static_cast<std::size_t>(i)]; k < offsets[static_cast<std::size_t>(i) + 1]; ++k) {
            constants[static_cast<std::size_t>(k)] = law.pairConstants(p.radius[i], p.radius[partners[static_cast<std::size_t>(k)]]);
        }
    }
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
