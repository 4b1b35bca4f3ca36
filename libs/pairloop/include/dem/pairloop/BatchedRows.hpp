#pragma once
/// \file BatchedRows.hpp
/// The pair loop's work on one share of the rows (PairLoop.hpp splits the rows over threads): the
/// scan of the listed pairs, the batches, the law's evaluation, the sums. No intrinsic here: the
/// vector scans and gathers are in libs/simd.

#include "dem/contact/PairForce.hpp"
#include "dem/contact/PairGeometry.hpp"
#include "dem/contact/PairState.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/neighbour/VerletList.hpp"
#include "dem/pairloop/PairBatch.hpp"
#include "dem/simd/InstructionSet.hpp"
#include "dem/simd/Lanes.hpp"
#include "dem/simd/PairGathers.hpp"
#include "dem/simd/PairScanAvx2.hpp"
#include "dem/simd/PairScanAvx512.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace dem::pairloop {

using neighbour::PairLoopStatistics;
using neighbour::VerletList;

/// Per-pair forces of one evaluation, kept only when an output asks for them (a write step).
struct PairForceRecord {
    std::vector<double> normalForce;              ///< F_n per list entry [N]
    std::vector<Eigen::Vector3d> tangentialForce; ///< f_t per list entry [N]
};

/// No pass behind the pair loop (computePairForces' default).
struct NoTrailing {
    static constexpr bool active = false;
    void operator()(int, Index, Index) const {}
};

/// A pass behind the pair loop: f(slot, begin, end) on the grains [begin, end) once their forces
/// are final (computePairForces). `slot` (0 to the thread count - 1) is never the same in two
/// calls at once: for the pass's own per-thread state.
template <class F>
struct Trailing {
    static constexpr bool active = true;
    F f;
    void operator()(int slot, Index begin, Index end) { f(slot, begin, end); }
};
template <class F>
Trailing<F> trailingPass(F f) {
    return {std::move(f)};
}

namespace detail {

/// Nearest image of r_i - r_j for positions wrapped into [0, L) (the time loop wraps them every
/// step): at most one period off, so a compare and a subtraction replace the division and
/// rounding of Box::minimumImage.
using NearestImage = Box::Displacement;

/// One call's share of the pair loop: rows [rowBegin, rowEnd). Forces on partners j < directEnd
/// go straight to p.force and p.torque; those on j >= directEnd (rows of a later thread) go to
/// the spill arrays, indexed from directEnd, which the caller adds in afterwards in a fixed order.
/// With a trailing pass (computePairForces), the grains [handOn.begin, rowEnd) are handed to it
/// as their forces become final.
struct HandOn {
    Index begin = 0;  ///< the first grain the loop hands on (the rest: the caller, after the spills)
    int block = 0;    ///< the share's number, for the pass
};
struct Rows {
    VerletList& list;
    ParticleArrays& p;
    NearestImage const& image;
    Eigen::Matrix3Xd const& velocity;
    Eigen::Matrix3Xd const& angularVelocity;
    double dt;
    PairForceRecord* record;
    Index rowBegin, rowEnd, directEnd;
    double* spillForce;
    double* spillTorque;
    HandOn handOn{};
};

/// Hands a share's grains [handOn.begin, rowEnd) to a trailing pass, in order, as they become final.
template <class Trailing>
struct TrailingGrains {
    Trailing& pass;
    int block;
    Index done, end;
    TrailingGrains(Trailing& t, Rows const& r) : pass(t), block(r.handOn.block), done(r.handOn.begin), end(r.rowEnd) {}
    /// Every grain below `limit` is final: its forces are summed and nothing reads it again.
    /// Handed on in whole runs of 8 grains (the integration's lane width) but at the end.
    void upTo(Index limit) {
        if constexpr (Trailing::active) {
            limit = limit >= end ? end : done + (limit - done) / 8 * 8;
            if (limit > done) {
                pass(block, done, limit);
                done = limit;
            }
        }
    }
};

/// r_ij = r_i - r_j of a listed pair (nearest image) and |r_ij|^2.
struct Separation {
    double x, y, z, squared;
};
inline Separation separation(double const* position, Index j, double xi, double yi, double zi, NearestImage const& image) {
    double dx = xi - position[3 * j], dy = yi - position[3 * j + 1];
    double const dz = zi - position[3 * j + 2];
    image.apply(dx, dy);
    return {dx, dy, dz, dx * dx + dy * dy + dz * dz};
}

/// Whether a listed pair at |r_ij|^2 interacts, without a square root: within the law's
/// interactionRange (touching, or held by a bridge). A pair that no longer does is released
/// (spring, bridge).
template <class Law>
bool interacting(Law const& law, contact::PairState& state, double squared, double touching) {
    double const range = law.interactionRange(state, touching);
    if (squared > range * range) {
        if (state.active()) Law::release(state);
        return false;
    }
    return true;
}

/// The batched loop (every law). The scan tests the listed pairs in list order, without a square
/// root, against the law's interactionRange (touching, or a held pair's reach), releases those
/// that no longer interact, and writes each listed pair at a batch's end, which only an
/// interacting pair advances (no branch on the test, whose outcome is as good as random): with
/// AVX-512 8 at a time (simd::scanLanes), with AVX2 4 at a time (simd::scanFour), else one by one
/// (below). Pairs in contact go to a PairBatch; the held pairs apart of a law that acts apart go
/// to a BridgeBatch (the scalar scan writes each pair at both batches' ends): their force is
/// normal only, so they skip the rotations, the spring and the torques. The rest of a pair (radii,
/// velocities, history, the law's constants) is gathered when its batch is evaluated. A full
/// batch is evaluated in loops over its pairs: geometry and kinematics, then the law (its
/// evaluate or evaluateApart), both without branches, so the compiler vectorises them and the
/// processor overlaps many pairs' square roots and divisions. The forces are then added in list
/// order, each straight to both grains (no running sum per row, which would branch at every row
/// change). A grain's sums thus come in another order than in one plain pass (the same to
/// round-off), still fixed by the list and its states. With a trailing pass, the grains below the
/// first row of either batch's pending pairs and below the scan are final after each batch's
/// evaluation: they go to the pass then.
template <class Law, class Trailing = NoTrailing>
PairLoopStatistics pairRowsBatched(Law const& law, Rows const& r, typename Law::PairConstants const* constants, Trailing&& trailing = {}) {
    auto& [list, p, image, velocity, angularVelocity, dt, record, rowBegin, rowEnd, directEnd, spillForce, spillTorque, _] = r;
    TrailingGrains<std::remove_reference_t<Trailing>> trail(trailing, r);
    [[maybe_unused]] constexpr int capacity = PairCandidates::capacity;
    PairLoopStatistics stats;
    [[maybe_unused]] auto const* const offsets = list.offsets().data();
    [[maybe_unused]] auto const* const partners = list.neighbours().data();
    auto* const states = list.states().data();
    // A law with rolling resistance: each pair's rolling torque, beside its state.
    [[maybe_unused]] Eigen::Vector3d* const rollingTorques = Law::hasRolling ? list.rollingTorques().data() : nullptr;
    double const* const x = p.position.data();
    double const* const radius = p.radius.data();
    double const* const v = velocity.data();
    double const* const w = angularVelocity.data();
    double* const force = p.force.data();
    double* const torque = p.torque.data();
    using lanes::load;
    using lanes::Real;
    using lanes::store;

    PairBatch<Law::constantColumns, Law::hasRolling> b;
    // Where the force on j of a pair goes: p.force, or the spill of rows of a later thread.
    // These lambdas hold copies of the pointers (captured by value), and the batches' evaluations
    // copy them again into locals: a store of a one-byte flag may change anything in memory as far
    // as the compiler knows, so it reloaded every pointer reached through a capture after each.
    auto forceOn = [=](Index j) { return j < directEnd ? force + 3 * j : spillForce + 3 * (j - directEnd); };
    auto torqueOn = [=](Index j) { return j < directEnd ? torque + 3 * j : spillTorque + 3 * (j - directEnd); };
    // F on row grain i, -F on its partner j.
    auto addForce = [=](Index i, Index j, double fx, double fy, double fz) {
        force[3 * i] += fx;
        force[3 * i + 1] += fy;
        force[3 * i + 2] += fz;
        double* const fj = forceOn(j);
        fj[0] -= fx;
        fj[1] -= fy;
        fj[2] -= fz;
    };
    // What either batch gathers of its pair m (grains i, j): radii, v_i - v_j and the law's
    // constants.
    auto gatherRadiiAndVelocity = [=, &law](auto& t, int m, Index i, Index j) {
        t.radiusI[m] = radius[i];
        t.radiusJ[m] = radius[j];
        t.dvx[m] = v[3 * i] - v[3 * j];
        t.dvy[m] = v[3 * i + 1] - v[3 * j + 1];
        t.dvz[m] = v[3 * i + 2] - v[3 * j + 2];
        if constexpr (Law::constantColumns > 0) {
            auto const c = constants != nullptr ? constants[t.slot[m]] : law.pairConstants(radius[i], radius[j]);
            for (int column = 0; column < Law::constantColumns; ++column) t.constant[column][m] = c[static_cast<std::size_t>(column)];
        }
    };
    // |r_ij| and the unit normal n = r_ij / |r_ij| of the lanes of pairs m .. m + lanes::width - 1.
    struct Normal {
        Real distance, x, y, z;
    };
    auto normalOf = [](PairCandidates const& t, int m) {
        auto const [distance, inverse] = lanes::rootAndInverse(load(t.distance2 + m));
        return Normal{distance, load(t.dx + m) * inverse, load(t.dy + m) * inverse, load(t.dz + m) * inverse};
    };

    auto evaluate = [&] {
        auto const gather = gatherRadiiAndVelocity;
        auto const add = addForce;
        auto const forceOnJ = forceOn;
        auto const torqueOnJ = torqueOn;
        auto* const pairStates = states;
        double const* const spin = w;
        double* const torques = torque;
        PairForceRecord* const forces = record;
        int const n = b.size;
        // The rest of each interacting pair: radii, v_i - v_j, w_i, w_j and its history.
        // Geometry and kinematics (docs/physics.md 3) of lanes m .. m + lanes::width - 1, stored in
        // the batch: n, g, the lever arms R - h/2, dg/dt = (v_i - v_j).n and v_t = v_rel -
        // (v_rel.n) n with v_rel = (v_i - v_j) - (a_i w_i + a_j w_j) x n.
        auto const geometry = [&b, normalOf](int m, Real ri, Real rj, Real dvx, Real dvy, Real dvz, Real wix, Real wiy,
                                             Real wiz, Real wjx, Real wjy, Real wjz) {
            auto const [distance, nx, ny, nz] = normalOf(b, m);
            Real const gap = distance - (ri + rj);
            Real const overlap = lanes::max(-gap, Real{});
            Real const ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
            Real const ax = ai * wix + aj * wjx;
            Real const ay = ai * wiy + aj * wjy;
            Real const az = ai * wiz + aj * wjz;
            Real const rx = dvx - (ay * nz - az * ny);
            Real const ry = dvy - (az * nx - ax * nz);
            Real const rz = dvz - (ax * ny - ay * nx);
            Real const rn = rx * nx + ry * ny + rz * nz;
            store(b.nx + m, nx);
            store(b.ny + m, ny);
            store(b.nz + m, nz);
            store(b.gap + m, gap);
            store(b.armI + m, ai);
            store(b.armJ + m, aj);
            store(b.separationRate + m, dvx * nx + dvy * ny + dvz * nz);
            store(b.vx + m, rx - rn * nx);
            store(b.vy + m, ry - rn * ny);
            store(b.vz + m, rz - rn * nz);
            if constexpr (Law::hasRolling) {
                store(b.rolling.wx + m, wix - wjx);
                store(b.rolling.wy + m, wiy - wjy);
                store(b.rolling.wz + m, wiz - wjz);
            }
        };
        // The partner of the pair 8 on is fetched into the cache while a pair is gathered (its
        // velocities, then its force and torque for the sums): the partners are all over a block
        // of rows, and their loads would wait on memory.
        auto const prefetchPartner = [=](Index j) {
            __builtin_prefetch(v + 3 * j);
            __builtin_prefetch(spin + 3 * j);
            __builtin_prefetch(forceOnJ(j), 1);
            __builtin_prefetch(torqueOnJ(j), 1);
        };
#ifdef DEM_PAIR_SCAN_ROWS
        if (Law::constantColumns == 0 || constants != nullptr) {
            b.pad();  // the candidates of the lanes past the end, which the geometry reads
            simd::gatherLanes<Law>(b, p.size(), radius, v, spin, pairStates, constants, prefetchPartner, geometry,
                                   Law::hasRolling ? rollingTorques->data() : nullptr);
        } else
#endif
        {
            for (int m = 0; m < n; ++m) {
                Index const i = b.row[m], j = b.partner[m];
                if (m + 8 < n) prefetchPartner(b.partner[m + 8]);
                auto const& state = pairStates[b.slot[m]];
                gather(b, m, i, j);
                b.wix[m] = spin[3 * i];
                b.wiy[m] = spin[3 * i + 1];
                b.wiz[m] = spin[3 * i + 2];
                b.wjx[m] = spin[3 * j];
                b.wjy[m] = spin[3 * j + 1];
                b.wjz[m] = spin[3 * j + 2];
                b.sx[m] = state.tangentialSpring.x();
                b.sy[m] = state.tangentialSpring.y();
                b.sz[m] = state.tangentialSpring.z();
                if constexpr (Law::actsApart) b.bridged[m] = state.bridge != 0 ? 1.0 : 0.0;
                if constexpr (Law::hasRolling) {
                    // The rolling torque of a pair that touched at the last evaluation; a new contact has none.
                    Eigen::Vector3d const held = state.contact != 0 ? rollingTorques[b.slot[m]] : Eigen::Vector3d::Zero();
                    b.rolling.mx[m] = held.x();
                    b.rolling.my[m] = held.y();
                    b.rolling.mz[m] = held.z();
                }
            }
            b.pad();
            for (int m = 0; m < n; m += lanes::width) {
                geometry(m, load(b.radiusI + m), load(b.radiusJ + m), load(b.dvx + m), load(b.dvy + m), load(b.dvz + m),
                         load(b.wix + m), load(b.wiy + m), load(b.wiz + m), load(b.wjx + m), load(b.wjy + m), load(b.wjz + m));
            }
        }
        law.evaluate(b, dt);
        // The sums, in list order (the statistics in a local as well, kept in registers).
        PairLoopStatistics overlaps = stats;
        for (int m = 0; m < n; ++m) {
            Index const i = b.row[m], j = b.partner[m];
            auto const k = b.slot[m];
            double const nx = b.nx[m], ny = b.ny[m], nz = b.nz[m];
            double const fn = b.normalForce[m], ftx = b.fx[m], fty = b.fy[m], ftz = b.fz[m];
            double const fx = fn * nx + ftx, fy = fn * ny + fty, fz = fn * nz + ftz;
            // tau_i = -a_i n x f_t, tau_j = -a_j n x f_t
            double const cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
            double const ai = b.armI[m], aj = b.armJ[m];
            add(i, j, fx, fy, fz);
            torques[3 * i] -= ai * cx;
            torques[3 * i + 1] -= ai * cy;
            torques[3 * i + 2] -= ai * cz;
            double* const tj = torqueOnJ(j);
            tj[0] -= aj * cx;
            tj[1] -= aj * cy;
            tj[2] -= aj * cz;
            if constexpr (Law::hasRolling) {
                // The rolling torque M on i and -M on j.
                double const mx = b.rolling.mx[m], my = b.rolling.my[m], mz = b.rolling.mz[m];
                torques[3 * i] += mx;
                torques[3 * i + 1] += my;
                torques[3 * i + 2] += mz;
                tj[0] -= mx;
                tj[1] -= my;
                tj[2] -= mz;
                rollingTorques[k] = Eigen::Vector3d(mx, my, mz);
            }
            auto& state = pairStates[k];
            state.tangentialSpring = Eigen::Vector3d(b.sx[m], b.sy[m], b.sz[m]);
            state.contact = b.contact[m];
            if constexpr (Law::actsApart) state.bridge = b.bridged[m] != 0.0 ? 1 : 0;
            double const gap = b.gap[m];
            if (gap < 0.0) overlaps.addOverlap(-gap, std::min(b.radiusI[m], b.radiusJ[m]), i, j);
            if (forces != nullptr) {
                forces->normalForce[static_cast<std::size_t>(k)] = fn;
                forces->tangentialForce[static_cast<std::size_t>(k)] = Eigen::Vector3d(ftx, fty, ftz);
            }
        }
        stats = overlaps;
        b.size = 0;
    };

    // Wet laws: the bridged pairs apart.
    [[maybe_unused]] BridgeBatch<Law::constantColumns> bridges;
    [[maybe_unused]] auto evaluateApart = [&] {
        if constexpr (Law::actsApart) {
            auto& c = bridges;
            auto const gather = gatherRadiiAndVelocity;  // locals, as in evaluate
            auto const add = addForce;
            auto* const pairStates = states;
            PairForceRecord* const forces = record;
            int const n = c.size;
#ifdef DEM_PAIR_SCAN_ROWS
            if (constants != nullptr) {
                simd::gatherLanes<Law, contact::PairState>(c, p.size(), radius, v, nullptr, nullptr, constants, nullptr, nullptr);
            } else
#endif
            for (int m = 0; m < n; ++m) {
                gather(c, m, c.row[m], c.partner[m]);
            }
            c.pad();
            // n, g and dg/dt as for a contact.
            for (int m = 0; m < n; m += lanes::width) {
                auto const [distance, nx, ny, nz] = normalOf(c, m);
                store(c.nx + m, nx);
                store(c.ny + m, ny);
                store(c.nz + m, nz);
                store(c.gap + m, distance - (load(c.radiusI + m) + load(c.radiusJ + m)));
                store(c.separationRate + m, load(c.dvx + m) * nx + load(c.dvy + m) * ny + load(c.dvz + m) * nz);
            }
            law.evaluateApart(c);
            for (int m = 0; m < n; ++m) {
                Index const i = c.row[m], j = c.partner[m];
                auto const k = c.slot[m];
                double const fn = c.normalForce[m];
                add(i, j, fn * c.nx[m], fn * c.ny[m], fn * c.nz[m]);
                // Apart: no spring (docs/physics.md 3), and the bridge holds or broke.
                auto& state = pairStates[k];
                state.tangentialSpring.setZero();
                state.contact = 0;
                state.bridge = c.bridged[m] != 0.0 ? 1 : 0;
                if constexpr (Law::hasRolling) rollingTorques[k].setZero();
                if (forces != nullptr) forces->normalForce[static_cast<std::size_t>(k)] = fn;
            }
            c.size = 0;
        }
    };

    // A copy the batches' stores cannot alias: through the reference, the compiler reloaded the
    // periods and flags at every listed pair.
    NearestImage const periods = image;
    // The batches' sizes, kept in registers during the scan (through memory, each pair's write
    // would wait for the last pair's size to come back from its store).
    int contacts = 0;
    [[maybe_unused]] int apart = 0;
    // Rows below scanRow are scanned in full; the batches' pending pairs hold rows from their
    // first on (and partners beyond): the grains below all of these are final.
    auto const afterBatch = [&](Index scanRow, int contactsLeft, [[maybe_unused]] int apartLeft) {
        if constexpr (std::remove_reference_t<Trailing>::active) {
            Index limit = scanRow;
            if (contactsLeft > 0) limit = std::min<Index>(limit, b.row[0]);
            if constexpr (Law::actsApart) {
                if (apartLeft > 0) limit = std::min<Index>(limit, bridges.row[0]);
            }
            trail.upTo(limit);
        }
    };
#ifdef DEM_PAIR_SCAN_ROWS
    simd::ListedPairs<contact::PairState> const listed{states, partners, list.rows().data(), offsets[rowBegin], offsets[rowEnd]};
#endif
#ifdef DEM_PAIR_SCAN_AVX512
    simd::scanLanes(law, listed, x, radius, p.size(), periods, b, bridges, contacts, apart, evaluate, evaluateApart, afterBatch);
#elif defined(DEM_PAIR_SCAN_AVX2)
    simd::scanFour(law, listed, x, radius, periods, b, bridges, contacts, apart, evaluate, evaluateApart, afterBatch);
#else
    for (Index i = rowBegin; i < rowEnd; ++i) {
        auto const begin = offsets[i], end = offsets[i + 1];
        double const xi = x[3 * i], yi = x[3 * i + 1], zi = x[3 * i + 2];
        double const ri = radius[i];
        for (auto k = begin; k < end; ++k) {
            // Every listed pair is written at a batch's end; only an interacting one advances
            // it. Which pairs interact is as good as random, so a branch on it would be
            // mispredicted about once per contact.
            Index const j = partners[k];
            Separation const d = separation(x, j, xi, yi, zi, periods);
            double const touching = ri + radius[j];
            double const range = law.interactionRange(states[k], touching);
            bool const interacts = d.squared <= range * range;
            bool inContact = true;
            if constexpr (Law::actsApart) inContact = d.squared <= touching * touching;
            // The pair is written at the end of both batches (wet laws): stores are cheaper than
            // picking one batch, by a branch (mispredicted) or through a pointer (which makes each
            // pair's stores wait for the last pair's choice).
            auto write = [&](PairCandidates& t, int m) {
                t.slot[m] = static_cast<std::int32_t>(k);
                t.row[m] = static_cast<std::int32_t>(i);
                t.partner[m] = static_cast<std::int32_t>(j);
                t.dx[m] = d.x;
                t.dy[m] = d.y;
                t.dz[m] = d.z;
                t.distance2[m] = d.squared;
            };
            write(b, contacts);
            contacts += static_cast<int>(interacts & inContact);
            if constexpr (Law::actsApart) {
                write(bridges, apart);
                apart += static_cast<int>(interacts & !inContact);
            }
            // No longer interacting, with a spring or bridge left: released (rare, so predicted).
            // One test of one number: tested apart, whether a pair was active (a third of the
            // listed pairs, at random) was a branch mispredicted about once per contact.
            unsigned const held = static_cast<unsigned>(states[k].bridge | states[k].contact);
            if ((held & static_cast<unsigned>(!interacts)) != 0) [[unlikely]] Law::release(states[k]);
            if (contacts == capacity) {
                b.size = contacts;
                evaluate();
                contacts = 0;
                afterBatch(i, contacts, apart);
            }
            if constexpr (Law::actsApart) {
                if (apart == capacity) {
                    bridges.size = apart;
                    evaluateApart();
                    apart = 0;
                    afterBatch(i, contacts, apart);
                }
            }
        }
    }
#endif
    b.size = contacts;
    if (b.size > 0) evaluate();
    if constexpr (Law::actsApart) {
        bridges.size = apart;
        if (bridges.size > 0) evaluateApart();
    }
    trail.upTo(rowEnd);
    return stats;
}

}  // namespace detail

}  // namespace dem::pairloop
