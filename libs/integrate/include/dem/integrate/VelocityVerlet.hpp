#pragma once
/// \file VelocityVerlet.hpp
/// Velocity Verlet for spheres, translation and rotation, in double precision; fixed grains are
/// never integrated. One step of length dt is
///   firstHalf:  v += dt/2 F/m,  w += dt/2 tau/I,  x += dt v
///   (forces at the new positions, with dashpot velocities from dampingVelocities)
///   secondHalf: v += dt/2 F/m,  w += dt/2 tau/I
///
/// The dashpots (gamma_n, gamma_t, the bridge's viscosity) need a velocity at the end of the step,
/// which is not known yet. `lagged` uses the half-step velocity v_{n+1/2} (LAMMPS, LIGGGHTS): its
/// restitution error is first order in dt. `predicted` (the default) uses
/// v* = v_{n+1/2} + dt/2 F_n/m, an explicit estimate of v_{n+1} whose error is second order, so
/// the restitution bias shrinks 4x per halving of dt instead of 2x (docs/physics.md 4.1 and 6.3; the
/// collision tests in tests/integrate measure both).

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "dem/simd/IntegratorAvx2.hpp"
#include "dem/simd/IntegratorAvx512.hpp"

namespace dem::integrate {

enum class DampingVelocity { predicted, lagged };

struct VelocityVerlet {
    DampingVelocity dampingVelocity = DampingVelocity::predicted;

    void firstHalf(ParticleArrays& p, double dt) const {
        double const half = 0.5 * dt;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            p.velocity.col(i) += (half * p.invMass[i]) * p.force.col(i);
            p.angularVelocity.col(i) += (half * p.invInertia[i]) * p.torque.col(i);
            p.position.col(i) += dt * p.velocity.col(i);
        }
    }

    /// The velocities the dashpots see at the end of this step, from p after firstHalf and
    /// before the forces are cleared (F still holds F_n).
    void dampingVelocities(ParticleArrays const& p, double dt, Eigen::Matrix3Xd& velocity,
                           Eigen::Matrix3Xd& angularVelocity) const {
        velocity = p.velocity;
        angularVelocity = p.angularVelocity;
        if (dampingVelocity == DampingVelocity::lagged) return;
        double const half = 0.5 * dt;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            velocity.col(i) += (half * p.invMass[i]) * p.force.col(i);
            angularVelocity.col(i) += (half * p.invInertia[i]) * p.torque.col(i);
        }
    }

    /// The first pass of a step, fused (TimeLoop): firstHalf, the wrap into the periodic box, the
    /// predicted damping velocities (only when dampingVelocity is predicted: the lagged ones are
    /// p.velocity itself, nothing is copied) and the cleared force and torque accumulators, in one
    /// sweep over the grains. The arithmetic of each grain is that of the separate passes, so the
    /// result is the same bit for bit. The buffers must have p's size. Grains [begin, end) only
    /// (end < 0: to the last), so that threads can each take a block of rows: every grain's
    /// arithmetic is its own, and the result does not depend on how the grains are cut.
    /// With `reference` (positions of p's size, the neighbour list's at its build), it returns the
    /// largest squared displacement of these grains from them (Box::displacement) after the wrap:
    /// the list's rebuild check without a pass of its own over the positions. Else 0.
    /// With `finishGravity`, each grain first gets the end of the previous step (endStep's
    /// arithmetic with that gravity, the same bits): the two passes of consecutive steps as one,
    /// where nothing looks at the grains in between (TimeLoop::advanceSteps).
    double beginStep(ParticleArrays& p, double dt, Box const& box, Eigen::Matrix3Xd& velocity,
                     Eigen::Matrix3Xd& angularVelocity, Index begin = 0, Index end = -1,
                     double const* reference = nullptr, Eigen::Vector3d const* finishGravity = nullptr) const {
        double const half = 0.5 * dt;
        bool const finish = finishGravity != nullptr;
        double const g[3] = {finish ? finishGravity->x() : 0.0, finish ? finishGravity->y() : 0.0,
                             finish ? finishGravity->z() : 0.0};
        double const* __restrict__ const m = p.mass.data();
        bool const predict = dampingVelocity == DampingVelocity::predicted;
        bool const px = box.periodicX(), py = box.periodicY();
        double const lx = box.periodX, ly = box.periodY;
        Index const n = p.size();
        double* __restrict__ const x = p.position.data();
        double* __restrict__ const v = p.velocity.data();
        double* __restrict__ const w = p.angularVelocity.data();
        double* __restrict__ const f = p.force.data();
        double* __restrict__ const t = p.torque.data();
        double* __restrict__ const vs = predict ? velocity.data() : nullptr;
        double* __restrict__ const ws = predict ? angularVelocity.data() : nullptr;
        double const* __restrict__ const im = p.invMass.data();
        double const* __restrict__ const ii = p.invInertia.data();
        std::uint8_t const* __restrict__ const fixed = p.fixed.data();
        auto const image = box.displacement();
        double largest = 0.0;
        Index i = begin;
#if defined(__AVX512F__)
        i = simd::beginEight(p, dt, box, velocity, angularVelocity, begin, end < 0 ? n : end, reference, finishGravity, largest,
                             dampingVelocity == DampingVelocity::predicted);
#elif defined(__AVX2__) && defined(__FMA__)
        i = simd::beginFour(p, dt, box, velocity, angularVelocity, begin, end < 0 ? n : end, reference, finishGravity, largest,
                            dampingVelocity == DampingVelocity::predicted);
#endif
        for (; i < (end < 0 ? n : end); ++i) {
            Index const a = 3 * i;
            if (fixed[i] == 0) {
                double const km = half * im[i], ki = half * ii[i];
                if (finish) finishGrain(i, km, ki, g, m, v, w, f, t);
                for (int d = 0; d < 3; ++d) {
                    v[a + d] += km * f[a + d];
                    w[a + d] += ki * t[a + d];
                    x[a + d] += dt * v[a + d];
                }
                if (predict) {
                    for (int d = 0; d < 3; ++d) {
                        vs[a + d] = v[a + d] + km * f[a + d];
                        ws[a + d] = w[a + d] + ki * t[a + d];
                    }
                }
            } else if (predict) {
                for (int d = 0; d < 3; ++d) {
                    vs[a + d] = v[a + d];
                    ws[a + d] = w[a + d];
                }
            }
            if (px && (x[a] < 0.0 || x[a] >= lx)) x[a] -= lx * std::floor(x[a] / lx);
            if (py && (x[a + 1] < 0.0 || x[a + 1] >= ly)) x[a + 1] -= ly * std::floor(x[a + 1] / ly);
            if (reference != nullptr) largest = std::max(largest, image.squared(x + a, reference + a));
            for (int d = 0; d < 3; ++d) {
                f[a + d] = 0.0;
                t[a + d] = 0.0;
            }
        }
        return largest;
    }


    /// The last pass of a step, fused (TimeLoop): F += m g on the mobile grains, then secondHalf;
    /// grains [begin, end) only (end < 0: to the last).
    void endStep(ParticleArrays& p, double dt, Eigen::Vector3d const& gravity, Index begin = 0, Index end = -1) const {
        double const half = 0.5 * dt;
        Index const n = p.size();
        double* __restrict__ const v = p.velocity.data();
        double* __restrict__ const w = p.angularVelocity.data();
        double* __restrict__ const f = p.force.data();
        double const* __restrict__ const t = p.torque.data();
        double const* __restrict__ const m = p.mass.data();
        double const* __restrict__ const im = p.invMass.data();
        double const* __restrict__ const ii = p.invInertia.data();
        std::uint8_t const* __restrict__ const fixed = p.fixed.data();
        double const g[3] = {gravity.x(), gravity.y(), gravity.z()};
        for (Index i = begin; i < (end < 0 ? n : end); ++i) {
            if (fixed[i] != 0) continue;
            finishGrain(i, half * im[i], half * ii[i], g, m, v, w, f, t);
        }
    }

    /// endStep's arithmetic on mobile grain i: F += m g, then v += dt/2 F/m, w += dt/2 tau/I
    /// (km = dt/2 / m, ki = dt/2 / I).
    static void finishGrain(Index i, double km, double ki, double const* g, double const* __restrict__ m, double* __restrict__ v,
                            double* __restrict__ w, double* __restrict__ f, double const* __restrict__ t) {
        Index const a = 3 * i;
        for (int d = 0; d < 3; ++d) {
            f[a + d] += m[i] * g[d];
            v[a + d] += km * f[a + d];
            w[a + d] += ki * t[a + d];
        }
    }

    void secondHalf(ParticleArrays& p, double dt) const {
        double const half = 0.5 * dt;
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            p.velocity.col(i) += (half * p.invMass[i]) * p.force.col(i);
            p.angularVelocity.col(i) += (half * p.invInertia[i]) * p.torque.col(i);
        }
    }
};

}  // namespace dem::integrate
