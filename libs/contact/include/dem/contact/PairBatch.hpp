#pragma once
/// \file PairBatch.hpp
/// Up to `capacity` interacting pairs side by side, one array per quantity (structure of
/// arrays), for the batched pair loop: the loop gathers the pairs' geometry,
/// kinematics and history into it, the law evaluates them lanes::width pairs at a time without
/// branches (ContactLaw::evaluate), and the loop adds the forces in list order. A pair's
/// arithmetic is that of ContactLaw::operator() for one pair. A wet law's bridged pairs that are
/// apart go to a BridgeBatch instead: their force is normal only, so they need neither the
/// rotations nor the spring (ContactLaw::evaluateApart).

#include "dem/core/Lanes.hpp"

#include <cstdint>

namespace dem::contact {

/// What the pair loop's scan of the list writes of each pair it keeps: the list entry, the two
/// grains, r_ij and |r_ij|^2: the first part of either batch (a wet law's scan writes each pair
/// at the end of both, without a branch, and advances the one it belongs to).
struct PairCandidates {
    static constexpr int capacity = 64;  ///< a whole number of lanes::width
    int size = 0;
    alignas(64) double dx[capacity], dy[capacity], dz[capacity], distance2[capacity];
    std::int32_t slot[capacity];     ///< the pair's list entry
    std::int32_t row[capacity];      ///< grain i
    std::int32_t partner[capacity];  ///< grain j

  protected:
    /// Entries size .. the next whole number of lanes, well apart (|r_ij| = 1 m); returns that number.
    int padCandidates() {
        int const end = (size + lanes::width - 1) / lanes::width * lanes::width;
        for (int m = size; m < end; ++m) {
            dx[m] = 1.0;
            dy[m] = dz[m] = 0.0;
            distance2[m] = 1.0;
            slot[m] = row[m] = partner[m] = -1;
        }
        return end;
    }
};

struct PairBatch : PairCandidates {
    // Gathered by the pair loop: v_i - v_j, w_i, w_j.
    alignas(64) double dvx[capacity], dvy[capacity], dvz[capacity];
    alignas(64) double wix[capacity], wiy[capacity], wiz[capacity], wjx[capacity], wjy[capacity], wjz[capacity];
    // Set by the pair loop.
    alignas(64) double nx[capacity], ny[capacity], nz[capacity];  ///< unit normal, from j to i
    double gap[capacity];                             ///< g [m]
    double radiusI[capacity], radiusJ[capacity];      ///< [m]
    double armI[capacity], armJ[capacity];            ///< lever arms R - h/2 [m]
    double separationRate[capacity];                  ///< dg/dt [m/s]
    double vx[capacity], vy[capacity], vz[capacity];  ///< tangential velocity [m/s]
    // The pair's history, read by the loop and updated by the law.
    double sx[capacity], sy[capacity], sz[capacity];  ///< tangential spring [m]
    std::uint8_t contact[capacity];  ///< set by the law: 1 where the grains overlap (the loop stores it in the state)
    // Wet laws only: whether a bridge joins the pair (1 or 0, a double for the lanes' masks; read
    // and updated by the law) and the bridge's constants (ContactLaw::pairConstants).
    double bridged[capacity];
    double pull[capacity], inverseDecay[capacity];  ///< kappa sqrt(R_i R_j) [N], 1 / lambda [1/m]
    // Set by the law.
    double normalForce[capacity];                     ///< F_n [N]
    double fx[capacity], fy[capacity], fz[capacity];  ///< f_t [N]

    /// Entries size .. the next whole number of lanes: pairs well apart, at rest and without
    /// history, so that the lanes past the end compute finite numbers that nothing reads.
    void pad() {
        int const begin = size, end = padCandidates();
        for (int m = begin; m < end; ++m) {
            dvx[m] = dvy[m] = dvz[m] = 0.0;
            wix[m] = wiy[m] = wiz[m] = wjx[m] = wjy[m] = wjz[m] = 0.0;
            radiusI[m] = radiusJ[m] = 0.25;
            sx[m] = sy[m] = sz[m] = 0.0;
            bridged[m] = pull[m] = inverseDecay[m] = 0.0;
        }
    }
};

/// Up to `capacity` bridged pairs that are apart (wet laws): a normal force only (capillary and
/// viscous), so the loop gathers neither angular velocities nor springs and adds no torque.
struct BridgeBatch : PairCandidates {
    // Gathered by the pair loop: radii, v_i - v_j, the bridge's constants (ContactLaw::pairConstants).
    alignas(64) double radiusI[capacity], radiusJ[capacity];
    alignas(64) double dvx[capacity], dvy[capacity], dvz[capacity];
    alignas(64) double pull[capacity], inverseDecay[capacity];  ///< kappa sqrt(R_i R_j) [N], 1 / lambda [1/m]
    // Set by the pair loop.
    alignas(64) double nx[capacity], ny[capacity], nz[capacity];  ///< unit normal, from j to i
    double gap[capacity];             ///< g [m]
    double separationRate[capacity];  ///< dg/dt [m/s]
    // Set by the law.
    double normalForce[capacity];  ///< F_n [N]
    double bridged[capacity];      ///< 1 while the bridge holds, 0 once it broke (g > d_rupt)

    /// As PairBatch::pad.
    void pad() {
        int const begin = size, end = padCandidates();
        for (int m = begin; m < end; ++m) {
            radiusI[m] = radiusJ[m] = 0.25;
            dvx[m] = dvy[m] = dvz[m] = 0.0;
            pull[m] = inverseDecay[m] = 0.0;
        }
    }
};

}  // namespace dem::contact
