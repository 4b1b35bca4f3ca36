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
/// the restitution bias shrinks 4x per halving of dt instead of 2x (physics.md 4.1 and 6.3; the
/// collision tests in tests/integrate measure both).

#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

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
