#pragma once
/// \file ServoWalls.hpp
/// Six frictionless planar walls around the grains, moved by a servo-control that holds the mean
/// normal stress on each pair of opposite walls at a target: the isotropic compaction of the
/// paper's section 2.2. A grain-wall contact is the normal spring-dashpot of the grains,
///   f = max(0, k_n h - gamma_n dg/dt),  h = overlap with the wall plane, m_eff = m  [N].
///
/// The servo corrects the error of the stress <sigma>, averaged over the response time T so that
/// single collisions do not count, at the modulus the packing shows: each axis' walls move at
///   u = (L/2) (sigma_target - <sigma>) / (M T),  |u| <= maxSpeed,
/// so that the error would vanish in one response time. M = -d<sigma>/d(strain) is measured
/// along the axis over every response time (the secant of the last step), and kept between
/// 1e-3 and 1 times the stiffness of the wall contacts alone, N k_n L / A (N the grains touching
/// the two walls, A the wall area), which is also its value until it has been measured. A loose
/// packing (soft, or with no measured modulus yet) is compressed at up to maxSpeed; near jamming,
/// where the packing is far softer than its wall contacts, the walls still close in at a useful
/// rate; a jammed, stiff packing is approached without overshooting.

#include "dem/boundary/BackgroundDrag.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>

namespace dem::boundary {

struct ServoWalls {
    static constexpr bool active = true;

    Eigen::Vector3d lower = Eigen::Vector3d::Zero();  ///< positions of the walls x-, y-, z- [m]
    Eigen::Vector3d upper = Eigen::Vector3d::Zero();  ///< positions of the walls x+, y+, z+ [m]
    double stiffness = 0.0;      ///< k_n [N/m]
    double damping = 0.0;        ///< gamma_n [N s/m]
    double targetStress = 0.0;   ///< [Pa]
    double maxSpeed = 0.0;       ///< [m/s]
    double responseTime = 0.0;   ///< T [s]
    /// Background drag of the preparation, F = -m v / dragTime on every mobile grain (0: none);
    /// see BackgroundDrag.hpp.
    double dragTime = 0.0;       ///< [s]
    /// Relative stress error within which the walls stand still, so that they stop feeding the
    /// packing energy once it holds the target (0: always corrected).
    double deadband = 0.0;
    /// Relative stress error beyond which standing walls move again (0: the dead band). A band wider
    /// than the dead band keeps the walls from flickering in and out of it, each restart a kick.
    double restartBand = 0.0;
    /// Integral time T_i of the servo (0: proportional only). A packing that creeps (rearranges under
    /// the stress) needs a steady wall speed that a proportional law gives only with a steady error:
    /// the integral term supplies it, and the stress reaches its target.
    double integralTime = 0.0;  ///< [s]
    /// Unloading: while targetStress is above unloadTarget it falls geometrically, by the factor
    /// unloadTarget / targetStress over unloadTime, so that the walls withdraw slowly enough for the
    /// packing to follow (a sudden release would turn its elastic energy into a burst of motion).
    double unloadTarget = 0.0;  ///< [Pa], 0: no unloading
    double unloadRate = 0.0;    ///< d ln(target) / dt while unloading [1/s]

    /// Start unloading from the present target to `target` over `duration`.
    void unloadTo(double target, double duration) {
        unloadTarget = target;
        unloadRate = duration > 0.0 ? std::log(targetStress / target) / duration : 0.0;
        if (unloadRate <= 0.0) targetStress = target;
        integral.fill(0.0);
    }

    std::array<bool, 3> holding{};         ///< the axis has reached its target once
    std::array<bool, 3> standing{};        ///< the axis' walls stand still (within the dead band)
    Eigen::Vector3d smoothedStress = Eigen::Vector3d::Zero();  ///< stress averaged over T [Pa]
    Eigen::Vector3d speed = Eigen::Vector3d::Zero();  ///< inward speed of each axis' walls [m/s]
    std::array<double, 6> wallForce{};     ///< this step: x-, x+, y-, y+, z-, z+ [N]
    std::array<int, 6> wallContacts{};     ///< this step
    // Sums since resetAverages(), for stresses averaged over a window.
    Eigen::Vector3d stressSum = Eigen::Vector3d::Zero();
    long long samples = 0;

    Eigen::Vector3d lengths() const { return upper - lower; }
    double volume() const { return lengths().prod(); }

    double area(int axis) const {
        Eigen::Vector3d const l = lengths();
        return l.prod() / l[axis];
    }

    /// The mean normal stress on the two walls of an axis this step [Pa].
    double stress(int axis) const {
        return 0.5 * (wallForce[2 * axis] + wallForce[2 * axis + 1]) / area(axis);
    }

    Eigen::Vector3d meanStress() const {
        return samples > 0 ? Eigen::Vector3d(stressSum / static_cast<double>(samples)) : Eigen::Vector3d::Zero();
    }

    void resetAverages() {
        stressSum.setZero();
        samples = 0;
    }

    /// Add the wall forces to the mobile grains; velocity is the damping velocity of the step.
    void apply(ParticleArrays& p, Eigen::Matrix3Xd const& velocity, double /*dt*/) {
        wallForce.fill(0.0);
        wallContacts.fill(0);
        applyBackgroundDrag(p, velocity, dragTime);
        for (Index i = 0; i < p.size(); ++i) {
            if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
            double const r = p.radius[i];
            for (int a = 0; a < 3; ++a) {
                double const x = p.position(a, i);
                double const v = velocity(a, i);
                double const gapLower = x - r - lower[a];  // d(gap)/dt = v - speed
                if (gapLower < 0.0) {
                    double const f = std::max(0.0, -stiffness * gapLower - damping * (v - speed[a]));
                    p.force(a, i) += f;
                    wallForce[static_cast<std::size_t>(2 * a)] += f;
                    ++wallContacts[static_cast<std::size_t>(2 * a)];
                }
                double const gapUpper = upper[a] - x - r;  // d(gap)/dt = -speed - v
                if (gapUpper < 0.0) {
                    double const f = std::max(0.0, -stiffness * gapUpper - damping * (-speed[a] - v));
                    p.force(a, i) -= f;
                    wallForce[static_cast<std::size_t>(2 * a + 1)] += f;
                    ++wallContacts[static_cast<std::size_t>(2 * a + 1)];
                }
            }
        }
        for (int a = 0; a < 3; ++a) stressSum[a] += stress(a);
        ++samples;
    }

    /// The servo: set each axis' wall speed from its stress and move the walls by it.
    void move(double dt) {
        if (unloadTarget > 0.0 && targetStress > unloadTarget) {
            targetStress = std::max(unloadTarget, targetStress * std::exp(-unloadRate * dt));
        }
        double const weight = std::min(1.0, dt / responseTime);
        for (int a = 0; a < 3; ++a) {
            auto const k = static_cast<std::size_t>(a);
            double const sigma = stress(a);
            smoothedStress[a] += weight * (sigma - smoothedStress[a]);
            if (!holding[k] && smoothedStress[a] >= targetStress) holding[k] = true;
            double const touching = std::max(1.0, 0.5 * (wallContacts[2 * k] + wallContacts[2 * k + 1]));
            double const length = upper[a] - lower[a];
            // The packing's modulus along the axis, -d<sigma>/d(strain), measured over each response
            // time and bounded by the stiffness of the wall contacts alone (the stiffest it can be).
            double const contactModulus = touching * stiffness * length / area(a);
            sinceUpdate[k] += dt;
            if (sinceUpdate[k] >= responseTime) {
                double const strain = (referenceLength[k] - length) / length;
                if (referenceLength[k] > 0.0 && std::abs(strain) > 0.0) {
                    double const measured = (smoothedStress[a] - referenceStress[k]) / strain;
                    if (measured > 0.0) modulus[k] = std::clamp(measured, 1e-3 * contactModulus, contactModulus);
                }
                referenceLength[k] = length;
                referenceStress[k] = smoothedStress[a];
                sinceUpdate[k] = 0.0;
            }
            double const m = modulus[k] > 0.0 ? modulus[k] : contactModulus;
            // Strain rate that removes the stress error in one response time, at the measured modulus.
            double const error = targetStress - smoothedStress[a];
            double const relative = std::abs(error) / targetStress;
            if (standing[k]) {
                standing[k] = relative <= std::max(deadband, restartBand);
            } else {
                standing[k] = relative <= deadband;
            }
            double u = 0.0;  // standing: close enough, the walls stand still and the packing comes to rest
            if (standing[k]) {
                integral[k] = 0.0;
            } else {
                double const gain = 0.5 * length / (m * responseTime);
                double const wanted = gain * (error + (integralTime > 0.0 ? integral[k] / integralTime : 0.0));
                u = std::clamp(wanted, -maxSpeed, maxSpeed);
                // Anti-windup: the integral grows only while the walls are not at their top speed.
                if (integralTime > 0.0 && std::abs(wanted) < maxSpeed) integral[k] += error * dt;
            }
            speed[a] = u;
            lower[a] += u * dt;
            upper[a] -= u * dt;
        }
    }

    std::array<double, 3> modulus{};          ///< measured modulus per axis [Pa], 0 until measured
    std::array<double, 3> referenceLength{};  ///< box length at the last modulus update [m]
    std::array<double, 3> referenceStress{};  ///< smoothed stress then [Pa]
    std::array<double, 3> sinceUpdate{};      ///< time since [s]
    std::array<double, 3> integral{};         ///< integral of the stress error [Pa s]
};

}  // namespace dem::boundary
