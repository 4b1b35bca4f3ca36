#pragma once
/// \file ContactLaw.hpp
/// The contact law composed at compile time from independent parts (architecture.md):
/// a normal part, a tangential part, and optionally a liquid bridge's cohesion and viscous force.
/// A dry law (Cohesion = NoCohesion) has no bridge and no reach: its kernel contains no capillary
/// code at all (`if constexpr`).

#include "dem/contact/PairForce.hpp"
#include "dem/contact/PairGeometry.hpp"
#include "dem/contact/PairState.hpp"
#include "dem/contact/cohesion/NoCohesion.hpp"
#include "dem/contact/viscous/NoViscous.hpp"

#include <type_traits>

namespace dem::contact {

template <class Normal, class Tangential, class Cohesion = NoCohesion, class Viscous = NoViscous>
struct ContactLaw {
    Normal normal;
    Tangential tangential;
    Cohesion cohesion;
    Viscous viscous;

    static constexpr bool hasCohesion = !std::is_same_v<Cohesion, NoCohesion>;
    static constexpr bool hasViscous = !std::is_same_v<Viscous, NoViscous>;
    static_assert(hasCohesion || !hasViscous, "the viscous force lives in a liquid bridge: it needs a cohesion part");

    /// How far beyond contact (gap > 0) the law can act: d_rupt for a wet law, 0 for a dry one [m].
    double reach() const {
        if constexpr (hasCohesion) return cohesion.reach();
        else return 0.0;
    }

    /// Whether a pair at this gap, in this state, exerts any force (the pair loop's early exit).
    bool interacts(double gap, PairState const& s) const {
        if (gap <= 0.0) return true;
        if constexpr (hasCohesion) return s.bridge != 0 && gap <= cohesion.reach();
        else return false;
    }

    /// Release the state of a pair that no longer interacts (its spring and, past d_rupt, its bridge).
    static void release(PairState& s) {
        s.tangentialSpring.setZero();
        s.contact = 0;
        s.bridge = 0;
    }

    /// The law's constants of one pair, a function of the radii only (the bridge's pull and decay
    /// rate; empty for a dry law), which the pair loop keeps per listed pair between list builds.
    using PairConstants = typename Cohesion::Constants;
    PairConstants pairConstants(double radiusI, double radiusJ) const { return cohesion.constants(radiusI, radiusJ); }

    /// The force on i for one pair, updating the pair's state (spring, bridge) for time step dt.
    PairForce operator()(PairGeometry const& g, PairKinematics const& k, PairState& s, double dt) const {
        return (*this)(g, k, s, dt, pairConstants(g.radiusI, g.radiusJ));
    }
    /// The same with the pair's constants given (pairConstants(R_i, R_j)): the same bits.
    PairForce operator()(PairGeometry const& g, PairKinematics const& k, PairState& s, double dt,
                         [[maybe_unused]] PairConstants const& constants) const {
        PairForce f;
        if (g.gap < 0.0) {
            s.contact = 1;
            f.contactForce = normal(-g.gap, k.separationRate);
            f.tangential = tangential(g.normal, k.tangentialVelocity, f.contactForce, dt, s.tangentialSpring);
            f.normal = f.contactForce;
        } else if (s.contact != 0) {
            s.tangentialSpring.setZero();  // physics.md 3: when h = 0, delta_t = 0 and f_t = 0
            s.contact = 0;
        }
        if constexpr (hasCohesion) {
            if (g.gap <= 0.0) s.bridge = 1;                           // forms (again) on contact
            else if (g.gap > cohesion.reach()) s.bridge = 0;          // breaks beyond d_rupt
            if (s.bridge != 0) {
                f.normal += cohesion(g.gap, constants);
                if constexpr (hasViscous) f.normal += viscous(g.gap, k.separationRate, g.radiusI, g.radiusJ);
            }
        }
        return f;
    }
};

}  // namespace dem::contact
