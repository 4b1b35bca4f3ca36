#pragma once
/// \file CoulombSpringDashpot.hpp

#include "dem/simd/Lanes.hpp"

#include <Eigen/Core>

#include <cmath>

namespace dem::contact {

/// Tangential spring-dashpot with the Coulomb cap (paper eq. 2, docs/physics.md section 3):
///   delta_t is kept in the current tangent plane (projected, magnitude kept), then
///   delta_t += v_t dt;  f_t* = -k_t delta_t - gamma_t v_t  [N];
///   if |f_t*| > mu f_contact:  f_t = mu f_contact f_t*/|f_t*|  and the spring is reset to
///   delta_t = -(f_t + gamma_t v_t) / k_t  (the reset that keeps f_t* = f_t on the cap).
/// The cap uses the repulsive contact force only, never the capillary pull (docs/physics.md section 3).
struct CoulombSpringDashpot {
    double stiffness = 0.0;  ///< k_t [N/m]
    double damping = 0.0;    ///< gamma_t [N s/m]
    double friction = 0.0;   ///< mu [-]

    /// One pair on plain numbers (T = double), or `lanes::width` pairs at once (T = lanes::Real),
    /// with the same arithmetic in each lane (to a few ulps where lanes::rsqrt is approximate) and
    /// no branch: n the unit normal, v the tangential velocity, s the spring (updated), f the
    /// force (out). It is `turn` and then `cap`.
    template <class T>
    void apply(T nx, T ny, T nz, T vx, T vy, T vz, T contactForce, double dt, T& sx, T& sy, T& sz, T& fx, T& fy,
               T& fz) const {
        turn(nx, ny, nz, vx, vy, vz, dt, sx, sy, sz);
        cap(vx, vy, vz, contactForce, compliance(), sx, sy, sz, fx, fy, fz);
    }

    /// The law's spring update of one step (ContactLaw): turn, stretched by v dt. `overlap` is
    /// for laws whose spring grows with the contact (MindlinSpringDashpot).
    template <class T>
    static void advance(T nx, T ny, T nz, T vx, T vy, T vz, double dt, [[maybe_unused]] T overlap, T& sx, T& sy, T& sz) {
        turn(nx, ny, nz, vx, vy, vz, dt, sx, sy, sz);
    }

    /// 1 / k_t, or 0 for a pure dashpot (k_t = 0), which keeps no stretch [m/N].
    double compliance() const { return stiffness > 0.0 ? 1.0 / stiffness : 0.0; }

    /// The spring rotated into the current tangent plane, keeping its length (a zero spring, or
    /// one along n, is left at its projection: zero), then stretched by v dt: s in, the trial
    /// spring out.
    template <class T, class Step>
    static void turn(T nx, T ny, T nz, T vx, T vy, T vz, Step dt, T& sx, T& sy, T& sz) {
        T const length2 = sx * sx + sy * sy + sz * sz;
        T const along = sx * nx + sy * ny + sz * nz;
        T const px = sx - along * nx, py = sy - along * ny, pz = sz - along * nz;
        T const projected2 = px * px + py * py + pz * pz;
        T const one = T{} + 1.0;
        T const stretch = lanes::select(projected2 > 0.0, lanes::sqrtRatio(length2, lanes::select(projected2 > 0.0, projected2, one)), one);
        sx = px * stretch + dt * vx;
        sy = py * stretch + dt * vy;
        sz = pz * stretch + dt * vz;
    }

    /// The trial force of the trial spring s, capped at mu f_contact: f (out), and s reset on the
    /// cap; `compliance` is compliance(), which a loop over batches computes once.
    template <class T>
    void cap(T vx, T vy, T vz, T contactForce, double compliance, T& sx, T& sy, T& sz, T& fx, T& fy, T& fz) const {
        capWith(stiffness, damping, compliance, friction, vx, vy, vz, contactForce, sx, sy, sz, fx, fy, fz);
    }

    /// The cap of a spring of stiffness k and damping gamma (numbers, or lanes of per-pair ones:
    /// MindlinSpringDashpot's), compliance 1 / k: the trial force -k s - gamma v, capped at
    /// mu f_contact, and on the cap the spring reset so that -k s - gamma v = f.
    template <class T, class K>
    static void capWith(K stiffness, K damping, K compliance, double friction, T vx, T vy, T vz, T contactForce, T& sx, T& sy,
                        T& sz, T& fx, T& fy, T& fz) {
        fx = -stiffness * sx - damping * vx;
        fy = -stiffness * sy - damping * vy;
        fz = -stiffness * sz - damping * vz;
        auto const slides = capLength(friction * contactForce, fx, fy, fz);
        // On the cap the spring is reset so that -k_t delta_t - gamma_t v_t = f_t.
        sx = lanes::select(slides, -(fx + damping * vx) * compliance, sx);
        sy = lanes::select(slides, -(fy + damping * vy) * compliance, sy);
        sz = lanes::select(slides, -(fz + damping * vz) * compliance, sz);
    }

    /// The vector (x, y, z) scaled onto the length `limit` where it is longer (in each lane);
    /// returns where it was (the Coulomb cap's, and the rolling torque's, ElasticPlasticRolling).
    template <class T>
    static auto capLength(T limit, T& x, T& y, T& z) {
        T const one = T{} + 1.0;
        T const magnitude2 = x * x + y * y + z * z;
        auto const over = magnitude2 > limit * limit;
        T const scale = limit * lanes::rsqrt(lanes::select(over, magnitude2, one));
        x = lanes::select(over, x * scale, x);
        y = lanes::select(over, y * scale, y);
        z = lanes::select(over, z * scale, z);
        return over;
    }

    Eigen::Vector3d operator()(Eigen::Vector3d const& normal, Eigen::Vector3d const& tangentialVelocity,
                               double contactForce, double dt, Eigen::Vector3d& spring) const {
        double sx = spring.x(), sy = spring.y(), sz = spring.z(), fx, fy, fz;
        apply(normal.x(), normal.y(), normal.z(), tangentialVelocity.x(), tangentialVelocity.y(), tangentialVelocity.z(),
              contactForce, dt, sx, sy, sz, fx, fy, fz);
        spring = Eigen::Vector3d(sx, sy, sz);
        return {fx, fy, fz};
    }
};

}  // namespace dem::contact
