#pragma once
/// \file ElasticPlasticRolling.hpp

#include "dem/contact/PairGeometry.hpp"
#include "dem/contact/tangential/CoulombSpringDashpot.hpp"
#include "dem/simd/Lanes.hpp"

namespace dem::contact {

/// Rolling resistance of the elastic-plastic spring type (`rollingModel epsd2;`, docs/physics.md
/// 3.4; the EPSD2 model of Ai et al., Powder Technol. 206, 2011, as LIGGGHTS names it): a
/// torque spring on the pair's relative rotation about the tangent plane, capped at the full
/// mobilisation torque,
///   w_t = (w_i - w_j) - ((w_i - w_j).n) n   (twisting about n is not resisted),
///   M* = M (turned into the current tangent plane, its length kept) - k_r w_t dt,
///   k_r = k_t R*^2   (k_t the tangential part's stiffness at the current overlap),
///   M = M* where |M*| <= mu_r R* f_contact, else M* scaled onto that cap,
/// with R* = R_i R_j / (R_i + R_j), f_contact the repulsive contact force (the friction cap's,
/// never the capillary pull) and M the torque on grain i (grain j gets -M: a pure couple, so the
/// pair's angular momentum is kept). M is the pair's rolling history, seen from grain i like the
/// tangential spring (it changes sign with the order of the pair); it starts at zero on contact
/// and is dropped when the grains part. No dashpot: EPSD2 has none.
struct ElasticPlasticRolling {
    double friction = 0.0;  ///< mu_r [-], the rolling friction coefficient

    /// One pair (T = double) or lanes of pairs (T = lanes::Real), the same arithmetic: n the unit
    /// normal, w = w_i - w_j, kt the tangential stiffness at this overlap [N/m], f_contact [N],
    /// M the torque on i (in: last step's, out: this step's) [N m]. Where the grains do not touch
    /// the caller masks M to zero.
    template <class T, class K>
    void apply(T nx, T ny, T nz, T wx, T wy, T wz, T radiusI, T radiusJ, K tangentialStiffness, T contactForce, double dt,
               T& mx, T& my, T& mz) const {
        T const reduced = reducedRadius(radiusI, radiusJ);
        T const stiffness = tangentialStiffness * reduced * reduced;  // k_r [N m]
        T const spin = wx * nx + wy * ny + wz * nz;
        // The increment -k_r w_t dt as the turn's "velocity" times dt.
        T const ux = -stiffness * (wx - spin * nx), uy = -stiffness * (wy - spin * ny), uz = -stiffness * (wz - spin * nz);
        CoulombSpringDashpot::turn(nx, ny, nz, ux, uy, uz, dt, mx, my, mz);
        CoulombSpringDashpot::capLength(friction * reduced * contactForce, mx, my, mz);
    }
};

}  // namespace dem::contact
