#pragma once
/// \file PairBatch.hpp
/// Up to `capacity` interacting pairs side by side, one array per quantity (structure of
/// arrays), for the batched pair loop: the loop gathers the pairs' geometry,
/// kinematics and history into it, the law evaluates them lanes::width pairs at a time without
/// branches (the law's evaluate), and the loop adds the forces in list order. A pair's
/// arithmetic is that of the law's operator() for one pair. The held pairs apart of a law that
/// acts apart (a wet law's bridged pairs) go to a BridgeBatch instead: their force is normal only,
/// so they need neither the rotations nor the spring (the law's evaluateApart). `Columns` is the
/// number of the law's per-pair constants (its constantColumns): constant[c] holds column c.

#include "dem/simd/Lanes.hpp"

#include <algorithm>
#include <cstdint>
#include <initializer_list>

namespace dem::pairloop {

/// What the pair loop's scan of the list writes of each pair it keeps: the list entry, the two
/// grains, r_ij and |r_ij|^2: the first part of either batch (a wet law's scan writes each pair
/// at the end of both, without a branch, and advances the one it belongs to).
struct PairCandidates {
    static constexpr int capacity = 64;  ///< a whole number of lanes::width
    /// Each array's entries: a batch, and one lane's room past a full one for pad's stores.
    /// Every array starts on a 64-byte line: with the 4-byte and 1-byte arrays of 72 entries
    /// packed, the arrays after them moved off the lines, GCC compiled the loops over them
    /// otherwise (with its multiply-adds fused elsewhere) and the flows' bits changed.
    static constexpr int length = capacity + lanes::width;
    int size = 0;
    alignas(64) double dx[length], dy[length], dz[length], distance2[length];
    alignas(64) std::int32_t slot[length];  ///< the pair's list entry
    alignas(64) std::int32_t row[length];  ///< grain i
    alignas(64) std::int32_t partner[length];  ///< grain j

  protected:
    /// Entries size .. the next whole number of lanes, well apart (|r_ij| = 1 m); returns that number.
    int padCandidates() {
        fill(dx, size, 1.0);
        fill(dy, size, 0.0);
        fill(dz, size, 0.0);
        fill(distance2, size, 1.0);
        fill(slot, size, -1);
        fill(row, size, -1);
        fill(partner, size, -1);
        return (size + lanes::width - 1) / lanes::width * lanes::width;
    }
    /// Entries at .. at + lanes::width of an array set to `value`: one lane's stores, whatever
    /// the batch's size (a loop to the next whole lane, 0 to 7 entries, was a call of memset
    /// per array, 25 per batch).
    template <class T>
    static void fill(T* array, int at, T value) {
        for (int l = 0; l < lanes::width; ++l) array[at + l] = value;
    }
};

/// What a law with rolling resistance needs of a batch's pairs besides the rest: the rolling
/// torque on grain i, read by the loop (zero for a new contact) and updated by the law, and the
/// relative spin w_i - w_j, set by the loop.
template <bool Rolling>
struct RollingColumns {
    static constexpr int length = PairCandidates::length;
    alignas(64) double mx[length], my[length], mz[length];  ///< [N m]
    alignas(64) double wx[length], wy[length], wz[length];  ///< [rad/s]
};
/// None for the other laws: no room, no work.
template <>
struct RollingColumns<false> {};

template <int Columns, bool Rolling = false>
struct PairBatch : PairCandidates {
    static constexpr bool holdsContacts = true;
    // Gathered by the pair loop: v_i - v_j, w_i, w_j.
    alignas(64) double dvx[length], dvy[length], dvz[length];
    alignas(64) double wix[length], wiy[length], wiz[length], wjx[length], wjy[length], wjz[length];
    // Set by the pair loop.
    alignas(64) double nx[length], ny[length], nz[length];  ///< unit normal, from j to i
    alignas(64) double gap[length];  ///< g [m]
    alignas(64) double radiusI[length], radiusJ[length];  ///< [m]
    alignas(64) double armI[length], armJ[length];  ///< lever arms R - h/2 [m]
    alignas(64) double separationRate[length];  ///< dg/dt [m/s]
    alignas(64) double vx[length], vy[length], vz[length];  ///< tangential velocity [m/s]
    // The pair's history, read by the loop and updated by the law.
    alignas(64) double sx[length], sy[length], sz[length];  ///< tangential spring [m]
    alignas(64) std::uint8_t contact[length];  ///< set by the law: 1 where the grains overlap (the loop stores it in the state)
    // Laws that act apart only: whether a bridge joins the pair (1 or 0, a double for the lanes'
    // masks; read and updated by the law).
    alignas(64) double bridged[length];
    /// The law's constants of each pair (its pairConstants), column by column. At least two
    /// columns, so that the arrays after them keep their places whatever the law.
    alignas(64) double constant[std::max(Columns, 2)][length];
    // Set by the law.
    alignas(64) double normalForce[length];  ///< F_n [N]
    alignas(64) double fx[length], fy[length], fz[length];  ///< f_t [N]
    // Last, so that the arrays before keep their places whatever the law.
    [[no_unique_address]] RollingColumns<Rolling> rolling;

    /// Entries size .. the next whole number of lanes: pairs well apart, at rest and without
    /// history, so that the lanes past the end compute finite numbers that nothing reads.
    void pad() {
        padCandidates();
        for (double* a : {dvx, dvy, dvz, wix, wiy, wiz, wjx, wjy, wjz, sx, sy, sz, bridged}) fill(a, size, 0.0);
        if constexpr (Rolling) {
            for (double* a : {rolling.mx, rolling.my, rolling.mz, rolling.wx, rolling.wy, rolling.wz}) fill(a, size, 0.0);
        }
        for (auto& column : constant) fill(column, size, 0.0);
        fill(radiusI, size, 0.25);
        fill(radiusJ, size, 0.25);
    }
};

/// Up to `capacity` held pairs that are apart (a wet law's bridged pairs): a normal force only
/// (capillary and viscous), so the loop gathers neither angular velocities nor springs and adds
/// no torque.
template <int Columns>
struct BridgeBatch : PairCandidates {
    static constexpr bool holdsContacts = false;
    // Gathered by the pair loop: radii, v_i - v_j, the law's constants (its pairConstants).
    alignas(64) double radiusI[length], radiusJ[length];
    alignas(64) double dvx[length], dvy[length], dvz[length];
    alignas(64) double constant[std::max(Columns, 2)][length];  ///< as PairBatch::constant
    // Set by the pair loop.
    alignas(64) double nx[length], ny[length], nz[length];  ///< unit normal, from j to i
    alignas(64) double gap[length];  ///< g [m]
    alignas(64) double separationRate[length];  ///< dg/dt [m/s]
    // Set by the law.
    alignas(64) double normalForce[length];  ///< F_n [N]
    alignas(64) double bridged[length];  ///< 1 while the bridge holds, 0 once it broke (g > d_rupt)

    /// As PairBatch::pad.
    void pad() {
        padCandidates();
        for (double* a : {dvx, dvy, dvz}) fill(a, size, 0.0);
        for (auto& column : constant) fill(column, size, 0.0);
        fill(radiusI, size, 0.25);
        fill(radiusJ, size, 0.25);
    }
};

}  // namespace dem::pairloop
