#pragma once
/// \file ContactLaw.hpp
/// The contact law composed at compile time from independent parts (docs/developer/architecture.md):
/// a normal part, a tangential part, and optionally a liquid bridge's cohesion and viscous force.
/// A dry law (Cohesion = NoCohesion) has no bridge and no reach: its kernel contains no capillary
/// code at all (`if constexpr`).

#include "dem/contact/PairBatch.hpp"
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

    /// The forces of a batch of interacting pairs (the batched pair loop), updating their
    /// springs, contact flags and (wet) bridge flags in the batch: for each pair what operator()
    /// gives. One loop without branches, lanes::width pairs at a time, over the batch padded to
    /// whole lanes (PairBatch::pad). The pair loop gives it the pairs in contact (g <= 0) and a wet
    /// law's bridged pairs apart to evaluateApart; a bridged pair apart in this batch would still
    /// get operator()'s force (its contact part masked away).
    void evaluate(PairBatch& b, double dt) const {
        using lanes::Real;
        int const n = b.size;  // read once: the stores below may alias it, as far as the compiler knows
        // The tangential part in two loops, turn and then cap (the arithmetic of
        // tangential.apply): each is a short chain of operations, so the processor overlaps many
        // lanes' square roots and divisions, where one loop's chain of two of each was the wait.
        for (int m = 0; m < n; m += lanes::width) {
            Real sx = lanes::load(b.sx + m), sy = lanes::load(b.sy + m), sz = lanes::load(b.sz + m);
            Tangential::turn(lanes::load(b.nx + m), lanes::load(b.ny + m), lanes::load(b.nz + m), lanes::load(b.vx + m),
                             lanes::load(b.vy + m), lanes::load(b.vz + m), dt, sx, sy, sz);
            lanes::store(b.sx + m, sx);
            lanes::store(b.sy + m, sy);
            lanes::store(b.sz + m, sz);
        }
        double const compliance = tangential.compliance();
        for (int m = 0; m < n; m += lanes::width) {
            Real const gap = lanes::load(b.gap + m);
            Real const rate = lanes::load(b.separationRate + m);
            auto const touching = gap < 0.0;
            Real const zero{};
            Real const contactForce = lanes::select(touching, normal(-gap, rate), zero);
            Real sx = lanes::load(b.sx + m), sy = lanes::load(b.sy + m), sz = lanes::load(b.sz + m), fx, fy, fz;
            tangential.cap(lanes::load(b.vx + m), lanes::load(b.vy + m), lanes::load(b.vz + m), contactForce, compliance, sx, sy,
                           sz, fx, fy, fz);
            // A pair at g = 0 exactly gets no force and loses its spring (docs/physics.md 3).
            lanes::store(b.sx + m, lanes::select(touching, sx, zero));
            lanes::store(b.sy + m, lanes::select(touching, sy, zero));
            lanes::store(b.sz + m, lanes::select(touching, sz, zero));
            lanes::store(b.fx + m, lanes::select(touching, fx, zero));
            lanes::store(b.fy + m, lanes::select(touching, fy, zero));
            lanes::store(b.fz + m, lanes::select(touching, fz, zero));
            Real normalForce = contactForce;
            if constexpr (hasCohesion) {
                // Forms (again) on contact, breaks beyond d_rupt; the forces act while it holds.
                auto const bridged = (gap <= 0.0) | ((lanes::load(b.bridged + m) != 0.0) & (gap <= cohesion.reach()));
                Real const capillary = cohesion(gap, lanes::load(b.pull + m), lanes::load(b.inverseDecay + m));
                normalForce = normalForce + lanes::select(bridged, capillary, zero);
                if constexpr (hasViscous) {
                    Real const force = viscous(gap, rate, lanes::load(b.radiusI + m), lanes::load(b.radiusJ + m));
                    normalForce = normalForce + lanes::select(bridged, force, zero);
                }
                lanes::store(b.bridged + m, lanes::select(bridged, zero + 1.0, zero));
            }
            lanes::store(b.normalForce + m, normalForce);
        }
        for (int m = 0; m < n; ++m) b.contact[m] = b.gap[m] < 0.0 ? 1 : 0;
    }

    /// The normal forces of a batch of bridged pairs that are apart (g > 0 as the pair loop found
    /// them), updating their bridge flags: what operator() gives such a pair (no contact force, no
    /// tangential force; the loop drops the spring), lanes::width pairs at a time. A pair found
    /// beyond d_rupt loses its bridge and gets no force. A wet law's only.
    void evaluateApart(BridgeBatch& b) const
        requires hasCohesion
    {
        using lanes::Real;
        int const n = b.size;
        for (int m = 0; m < n; m += lanes::width) {
            Real const gap = lanes::load(b.gap + m);
            Real const zero{};
            // 0 < g, or g = 0 where the scan's test of |r_ij|^2 rounds the other way (no contact force then either).
            auto const bridged = gap <= cohesion.reach();
            Real force = zero + cohesion(gap, lanes::load(b.pull + m), lanes::load(b.inverseDecay + m));
            if constexpr (hasViscous) {
                force = force + viscous(gap, lanes::load(b.separationRate + m), lanes::load(b.radiusI + m),
                                        lanes::load(b.radiusJ + m));
            }
            lanes::store(b.normalForce + m, lanes::select(bridged, force, zero));
            lanes::store(b.bridged + m, lanes::select(bridged, zero + 1.0, zero));
        }
    }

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
            s.tangentialSpring.setZero();  // docs/physics.md 3: when h = 0, delta_t = 0 and f_t = 0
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
