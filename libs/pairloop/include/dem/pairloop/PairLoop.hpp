#pragma once
/// \file PairLoop.hpp
/// The one pair loop: every listed pair, its nearest image, the law, Newton's third law.
/// Instantiated once per contact law (libs/contact registeredLaws); no virtual call or allocation
/// inside. This is the driver: the rows cut over threads, the spills, the trailing pass; the work
/// on one share of rows is BatchedRows.hpp's.

#include "dem/contact/PairLaw.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/pairloop/BatchedRows.hpp"

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dem::pairloop {

/// Add the pair forces and torques of `law` to p.force and p.torque, using the velocities
/// `velocity` and `angularVelocity` in the dashpots (the predicted or the lagged ones), and update
/// every pair's state. With a record, also keep every listed pair's force. `constants`, where
/// given, holds law.pairConstants(R_i, R_j) of every listed pair (fillPairConstants, after each
/// build): the same forces, without the square roots and divisions of the bridge's constants.
///
/// Threads (OpenMP): the rows are cut into one contiguous block per thread with about equal
/// numbers of pairs (VerletList::partition, fixed at each rebuild). A thread writes the forces on
/// its own rows' grains directly and those on later grains into its own spill arrays; after the
/// loop each thread adds the earlier threads' spills onto its own grains, in thread order. The
/// result depends only on the thread count, never on timing; on one thread there is no spill and
/// the sums are those of a single pass.
///
/// `trailing` (active: a pass over the grains, TimeLoop's integration) gets each grain once its
/// forces are final and nothing in the loop reads it again, as trailing(slot, begin, end) for
/// runs of grains in order: a grain is final once the scan has passed its row and no pair
/// waiting in a batch holds it, so the pass finds it still in the cache. With threads, block t
/// hands on its grains beyond every earlier block's partners (its spill) during its loop (slot
/// t), and the rest once the loop is done, with their spills, cut evenly over the threads (slot:
/// the thread's number).
template <contact::PairLaw Law, class Trailing = NoTrailing>
PairLoopStatistics computePairForces(Law const& law, VerletList& list, ParticleArrays& p, Box const& box,
                                     Eigen::Matrix3Xd const& velocity, Eigen::Matrix3Xd const& angularVelocity,
                                     double dt, PairForceRecord* record = nullptr,
                                     typename Law::PairConstants const* constants = nullptr, Trailing&& trailing = {}) {
    if (record != nullptr) {
        record->normalForce.assign(list.pairCount(), 0.0);
        record->tangentialForce.assign(list.pairCount(), Eigen::Vector3d::Zero());
    }
    detail::NearestImage const image = box.displacement();
    Index const n = p.size();
    int const threads = list.threadCount();
    if (threads <= 1 || static_cast<Index>(list.offsets().size()) != n + 1) {
        detail::Rows const rows{list, p, image, velocity, angularVelocity, dt, record, 0, n, n, nullptr, nullptr};
        return detail::pairRowsBatched(law, rows, constants, trailing);
    }
    auto& blocks = list.partition();
    // Block t's first grain that no earlier block reads or spills onto.
    auto const trailBegin = [&](int t) {
        auto const& b = blocks[static_cast<std::size_t>(t)];
        Index first = b.rowBegin;
        for (int u = 0; u < t; ++u) {
            auto const& earlier = blocks[static_cast<std::size_t>(u)];
            first = std::max(first, earlier.rowEnd + static_cast<Index>(earlier.spillForce.size() / 3));
        }
        return std::min(first, b.rowEnd);
    };
    auto const evaluate = [&](int t) {
        auto& b = blocks[static_cast<std::size_t>(t)];
        std::fill(b.spillForce.begin(), b.spillForce.end(), 0.0);
        std::fill(b.spillTorque.begin(), b.spillTorque.end(), 0.0);
        detail::Rows const rows{list,     p,          image,    velocity,           angularVelocity,     dt,
                                record,   b.rowBegin, b.rowEnd, b.rowEnd,           b.spillForce.data(), b.spillTorque.data(),
                                {trailBegin(t), t}};
        b.statistics = detail::pairRowsBatched(law, rows, constants, trailing);
    };
    // The spills of the earlier blocks that fall on block `owner`'s grains [from, to), in block
    // order: each grain gets its own rows' forces first, then the earlier blocks' in order,
    // whoever adds them.
    auto const addSpills = [&](int owner, Index from, Index to) {
        double* const force = p.force.data();
        double* const torque = p.torque.data();
        for (int t = 0; t < owner; ++t) {
            auto const& b = blocks[static_cast<std::size_t>(t)];
            auto const spillEnd = b.rowEnd + static_cast<Index>(b.spillForce.size() / 3);
            Index const lo = std::max(from, b.rowEnd), hi = std::min(to, spillEnd);
            for (auto k = static_cast<std::size_t>(3 * (lo - b.rowEnd)); k < static_cast<std::size_t>(3 * (hi - b.rowEnd)); ++k) {
                force[3 * static_cast<std::size_t>(b.rowEnd) + k] += b.spillForce[k];
                torque[3 * static_cast<std::size_t>(b.rowEnd) + k] += b.spillTorque[k];
            }
        }
    };
    // After the loop: the grains that earlier blocks read or spilled onto, [rowBegin, trailBegin)
    // of each block (every spill falls there), cut evenly over the team: their spills, then the
    // trailing pass (as `member`, which no other thread is then). One thread alone had them all
    // to do while the others waited: a fifth of a block on the full-size flow.
    auto const finishHeld = [&](int member, int team) {
        Index total = 0;
        for (int t = 0; t < threads; ++t) total += trailBegin(t) - blocks[static_cast<std::size_t>(t)].rowBegin;
        Index const from = total * member / team, to = total * (member + 1) / team;
        Index seen = 0;
        for (int t = 0; t < threads && seen < to; ++t) {
            Index const begin = blocks[static_cast<std::size_t>(t)].rowBegin, held = trailBegin(t) - begin;
            Index const a = begin + std::max(from, seen) - seen, b = begin + std::min(to, seen + held) - seen;
            if (a < b) {
                addSpills(t, a, b);
                if constexpr (std::remove_reference_t<Trailing>::active) trailing(member, a, b);
            }
            seen += held;
        }
    };
#ifdef _OPENMP
    // One block per thread; a team smaller than asked takes the blocks in turn.
#pragma omp parallel num_threads(threads)
    {
        int const team = omp_get_num_threads();
        for (int t = omp_get_thread_num(); t < threads; t += team) evaluate(t);
#pragma omp barrier
        finishHeld(omp_get_thread_num(), team);
    }
#else
    for (int t = 0; t < threads; ++t) evaluate(t);
    finishHeld(0, 1);
#endif
    PairLoopStatistics stats;
    for (int t = 0; t < threads; ++t) stats.merge(blocks[static_cast<std::size_t>(t)].statistics);
    return stats;
}

/// law.pairConstants(R_i, R_j) of the listed pairs of rows [rowBegin, rowEnd) into `constants`
/// (sized to the list's pairs), for computePairForces until the next build.
template <contact::PairLaw Law>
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
    out.rolling = list.keepsRollingTorques();
    Index c = 0;
    for (Index i = 0; i + 1 < static_cast<Index>(offsets.size()); ++i) {
        for (auto k = offsets[static_cast<std::size_t>(i)]; k < offsets[static_cast<std::size_t>(i) + 1]; ++k) {
            auto const& s = states[static_cast<std::size_t>(k)];
            if (!s.active()) continue;
            auto const j = partners[static_cast<std::size_t>(k)];
            out.ids[static_cast<std::size_t>(c)] = {p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]};
            out.tangentialSpring.col(c) = s.tangentialSpring;
            out.bridge[static_cast<std::size_t>(c)] = s.bridge;
            if (out.rolling) out.rollingTorque.col(c) = list.rollingTorques()[static_cast<std::size_t>(k)];
            if (record != nullptr) {
                out.normalForce[c] = record->normalForce[static_cast<std::size_t>(k)];
                out.tangentialForce.col(c) = record->tangentialForce[static_cast<std::size_t>(k)];
            }
            ++c;
        }
    }
    return out;
}

}  // namespace dem::pairloop
