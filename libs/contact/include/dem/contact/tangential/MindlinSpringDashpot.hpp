#pragma once
/// \file MindlinSpringDashpot.hpp

#include "dem/contact/normal/HertzSpringDashpot.hpp"
#include "dem/contact/tangential/CoulombSpringDashpot.hpp"
#include "dem/simd/Lanes.hpp"

#include <array>
#include <cmath>

namespace dem::contact {

/// Tangential spring-dashpot of a Hertz contact (Mindlin, no micro-slip), with the Coulomb cap
/// (docs/physics.md 3.2), in the incremental form of LAMMPS' `mindlin/force`: the elastic force
/// grows by -k_t v_t dt each step with the stiffness and damping of the current contact,
///   k_t = 8 G* sqrt(R* h),  gamma_t = 2 zeta sqrt(8 G* sqrt(R*) m* / 6) h^(1/4),
///   G* = E / (4 (2 - nu) (1 + nu))  (two grains of one material),
/// zeta the normal part's damping ratio (HertzSpringDashpot), so that the tangential damping is
/// LIGGGHTS' -2 sqrt(5/6) beta sqrt(S_t m*), S_t = 8 G* sqrt(R* h), with its beta = -zeta/sqrt(5).
/// The spring it keeps is that elastic force over 8 G* sqrt(R*), s = -F_e / (8 G* sqrt(R*))
/// [m^1.5], turned with n and grown by sqrt(h) v_t dt; the trial force -8 G* sqrt(R*) s -
/// gamma_t v_t is capped at mu f_contact and the spring reset on the cap as the linear part's.
/// (A spring kept as a displacement, -k_t(h) delta_t, would push along the sliding once k_t grows
/// faster than the spring is reset: on loading, where the damping carries most of the cap.)
struct MindlinSpringDashpot {
    double effectiveShearModulus = 0.0;  ///< G* [Pa]
    double dampingRatio = 0.0;           ///< zeta [-], the normal part's
    double friction = 0.0;               ///< mu [-]
    double density = 0.0;                ///< rho [kg/m^3], for the pair's m*

    static MindlinSpringDashpot of(double youngModulus, double poissonRatio, double dampingRatio, double friction,
                                   double density) {
        return {youngModulus / (4.0 * (2.0 - poissonRatio) * (1.0 + poissonRatio)), dampingRatio, friction, density};
    }

    /// Per pair: column 0 the stiffness 8 G* sqrt(R*) [N/m^1.5], column 1 its inverse, column 2
    /// the damping 2 zeta sqrt(8 G* sqrt(R*) m* / 6) [N s/m^1.25].
    static constexpr int constantColumns = 3;
    using Constants = std::array<double, constantColumns>;
    Constants constants(double radiusI, double radiusJ) const {
        double const stiffness = 8.0 * effectiveShearModulus * std::sqrt(reducedRadius(radiusI, radiusJ));
        double const mass = HertzSpringDashpot::effectiveMass(density, radiusI, radiusJ);
        return {stiffness, 1.0 / stiffness, 2.0 * dampingRatio * std::sqrt(stiffness * mass / 6.0)};
    }
    /// k_t = 8 G* sqrt(R* h) [N/m] and gamma_t [N s/m] at overlap h (the start-up report's limits).
    double stiffnessAt(double radiusI, double radiusJ, double overlap) const {
        return constants(radiusI, radiusJ)[0] * std::sqrt(overlap);
    }
    double dampingAt(double radiusI, double radiusJ, double overlap) const {
        return constants(radiusI, radiusJ)[2] * std::sqrt(std::sqrt(overlap));
    }

    /// k_t = 8 G* sqrt(R* h) of one pair or of lanes of pairs at overlap h, from the pair's
    /// constants c (the rolling part's stiffness k_t R*^2).
    template <class T>
    static T stiffnessOf(T overlap, std::array<T, constantColumns> const& c) {
        return c[0] * lanes::sqrt(lanes::max(overlap, T{} + 0.0));
    }

    /// The spring's update of one step: turned into the current tangent plane, then grown by
    /// sqrt(h) v dt.
    template <class T>
    static void advance(T nx, T ny, T nz, T vx, T vy, T vz, double dt, T overlap, T& sx, T& sy, T& sz) {
        CoulombSpringDashpot::turn(nx, ny, nz, vx, vy, vz, dt * lanes::sqrt(lanes::max(overlap, T{} + 0.0)), sx, sy, sz);
    }

    /// Unused: the compliance is per pair (column 1).
    static constexpr double compliance() { return 0.0; }

    /// The trial force of the trial spring s at overlap h, capped at mu f_contact: f (out), and s
    /// reset on the cap. c the pair's constants.
    template <class T>
    void cap(T vx, T vy, T vz, T contactForce, T overlap, std::array<T, constantColumns> const& c, double, T& sx, T& sy,
             T& sz, T& fx, T& fy, T& fz) const {
        T const damping = c[2] * lanes::sqrt(lanes::sqrt(lanes::max(overlap, T{} + 0.0)));  // gamma_t
        // The stiffness 8 G* sqrt(R*) and its inverse: the spring is the elastic force over it.
        CoulombSpringDashpot::capWith(c[0], damping, c[1], friction, vx, vy, vz, contactForce, sx, sy, sz, fx, fy, fz);
    }
};

}  // namespace dem::contact
