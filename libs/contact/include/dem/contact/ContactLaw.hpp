#pragma once
/// \file ContactLaw.hpp
/// The contact law composed at compile time from independent parts (docs/developer/architecture.md):
/// a normal part, a tangential part, optionally a liquid bridge's cohesion and viscous force, and
/// optionally a rolling resistance. A dry law (Cohesion = NoCohesion) has no bridge and no reach:
/// its kernel contains no capillary code at all (`if constexpr`); a law without rolling
/// resistance (Rolling = NoRolling) neither computes nor keeps a rolling torque.

#include "dem/contact/PairForce.hpp"
#include "dem/contact/PairGeometry.hpp"
#include "dem/contact/PairState.hpp"
#include "dem/contact/cohesion/NoCohesion.hpp"
#include "dem/contact/rolling/NoRolling.hpp"
#include "dem/contact/viscous/NoViscous.hpp"

#include "dem/simd/Lanes.hpp"

#include <array>
#include <type_traits>

namespace dem::contact {

/// A part's number of per-pair constants: its constantColumns, or none.
template <class Part>
constexpr int columnsOf() {
    if constexpr (requires { Part::constantColumns; }) return Part::constantColumns;
    else return 0;
}

template <class Normal, class Tangential, class Cohesion = NoCohesion, class Viscous = NoViscous, class Rolling = NoRolling>
struct ContactLaw {
    Normal normal;
    Tangential tangential;
    Cohesion cohesion;
    Viscous viscous;
    [[no_unique_address]] Rolling rolling{};

    static constexpr bool hasCohesion = !std::is_same_v<Cohesion, NoCohesion>;
    static constexpr bool hasViscous = !std::is_same_v<Viscous, NoViscous>;
    /// Whether the law resists rolling: its pairs then keep a rolling torque besides their
    /// PairState (the list's rollingTorques(), contacts.vtp's rollingTorque).
    static constexpr bool hasRolling = !std::is_same_v<Rolling, NoRolling>;
    static_assert(hasCohesion || !hasViscous, "the viscous force lives in a liquid bridge: it needs a cohesion part");

    /// Whether some pairs apart interact (a wet law's bridged pairs): the pair loop then puts
    /// them in a batch of their own (evaluateApart).
    static constexpr bool actsApart = hasCohesion;

    /// How far apart the centres of a pair may be while it interacts, for a pair whose grains
    /// touch at `touching` (R_i + R_j): touching, or touching + d_rupt where a bridge holds it
    /// (`held`). The one place that says how far a pair reaches: on one pair (double, bool), on
    /// lanes of pairs, and on the vector scans' own numbers (an AVX-512 bit mask, an AVX2 blend
    /// mask: lanes::select).
    template <class T, class Held>
    T interactionRange(T touching, [[maybe_unused]] Held held) const {
        if constexpr (hasCohesion) return lanes::select(held, touching + cohesion.reach(), touching);
        else return touching;
    }
    double interactionRange(PairState const& s, double touching) const { return interactionRange(touching, s.bridge != 0); }

    /// How far beyond contact (gap > 0) a held pair still interacts: d_rupt for a wet law, 0 for
    /// a dry one [m] (the Verlet list's reach).
    double reach() const { return interactionRange(0.0, true); }

    /// Whether a pair at this gap, in this state, exerts any force.
    bool interacts(double gap, PairState const& s) const { return gap <= interactionRange(s, 0.0); }

    /// Release the state of a pair that no longer interacts (its spring and, past d_rupt, its bridge).
    static void release(PairState& s) {
        s.tangentialSpring.setZero();
        s.contact = 0;
        s.bridge = 0;
    }

    /// The law's constants of one pair, a function of the radii only (a Hertz contact's stiffness
    /// and damping, the bridge's pull and decay rate; none for the paper's dry law), which the pair
    /// loop keeps per listed pair between list builds: constantColumns doubles, nothing else, the
    /// normal part's first, then the tangential part's, then the cohesion part's.
    static constexpr int normalColumns = columnsOf<Normal>();
    static constexpr int tangentialColumns = columnsOf<Tangential>();
    static constexpr int cohesionColumns = Cohesion::constantColumns;
    static constexpr int constantColumns = normalColumns + tangentialColumns + cohesionColumns;
    using PairConstants = std::array<double, constantColumns>;
    PairConstants pairConstants(double radiusI, double radiusJ) const {
        PairConstants c{};
        auto const put = [&c](int first, auto const& part) {
            for (std::size_t k = 0; k < part.size(); ++k) c[static_cast<std::size_t>(first) + k] = part[k];
        };
        if constexpr (normalColumns > 0) put(0, normal.constants(radiusI, radiusJ));
        if constexpr (tangentialColumns > 0) put(normalColumns, tangential.constants(radiusI, radiusJ));
        if constexpr (cohesionColumns > 0) put(normalColumns + tangentialColumns, cohesion.constants(radiusI, radiusJ));
        return c;
    }

    /// Columns [first, first + count) of a batch's constants, lanes m .. m + lanes::width - 1.
    template <int first, int count, class Batch>
    static std::array<lanes::Real, count> columns(Batch const& b, int m) {
        std::array<lanes::Real, count> c;
        for (int k = 0; k < count; ++k) c[static_cast<std::size_t>(k)] = lanes::load(b.constant[first + k] + m);
        return c;
    }
    /// The same of one pair's constants.
    template <int first, int count>
    static std::array<double, count> columns(PairConstants const& constants) {
        std::array<double, count> c;
        for (int k = 0; k < count; ++k) c[static_cast<std::size_t>(k)] = constants[static_cast<std::size_t>(first + k)];
        return c;
    }

    /// The tangential part's stiffness k_t at overlap h (one pair or lanes), for the rolling part.
    template <class T>
    T tangentialStiffness([[maybe_unused]] T overlap, [[maybe_unused]] std::array<T, tangentialColumns> const& tc) const {
        if constexpr (tangentialColumns > 0) return Tangential::stiffnessOf(overlap, tc);
        else return T{} + tangential.stiffness;
    }

    /// The contact forces of one pair (T = double) or of lanes of pairs (T = lanes::Real), the
    /// same arithmetic: the normal part's f_contact at overlap h (> 0 where `touching`) and the
    /// tangential part's capped force f on the trial spring s (updated; its turn comes first),
    /// where the grains touch; zero force and no spring where they do not (g = 0 exactly:
    /// docs/physics.md 3). nc, tc: the parts' constants.
    template <class T, class Touching>
    void contactBody(Touching touching, T overlap, T rate, T vx, T vy, T vz,
                     std::array<T, normalColumns> const& nc, std::array<T, tangentialColumns> const& tc, double compliance,
                     T& contactForce, T& sx, T& sy, T& sz, T& fx, T& fy, T& fz) const {
        T const zero = T{} + 0.0;
        T elastic;
        if constexpr (normalColumns > 0) elastic = normal(overlap, rate, nc);
        else elastic = normal(overlap, rate);
        contactForce = lanes::select(touching, elastic, zero);
        if constexpr (tangentialColumns > 0) tangential.cap(vx, vy, vz, contactForce, overlap, tc, compliance, sx, sy, sz, fx, fy, fz);
        else tangential.cap(vx, vy, vz, contactForce, compliance, sx, sy, sz, fx, fy, fz);
        sx = lanes::select(touching, sx, zero);
        sy = lanes::select(touching, sy, zero);
        sz = lanes::select(touching, sz, zero);
        fx = lanes::select(touching, fx, zero);
        fy = lanes::select(touching, fy, zero);
        fz = lanes::select(touching, fz, zero);
    }

    /// The forces of a batch of interacting pairs (the batched pair loop), updating their
    /// springs, contact flags and (wet) bridge flags in the batch: for each pair what operator()
    /// gives. One loop without branches, lanes::width pairs at a time, over the batch padded to
    /// whole lanes (PairBatch::pad). The pair loop gives it the pairs in contact (g <= 0) and a wet
    /// law's bridged pairs apart to evaluateApart; a bridged pair apart in this batch would still
    /// get operator()'s force (its contact part masked away). Batch: the pair loop's PairBatch.
    template <class Batch>
    void evaluate(Batch& b, double dt) const {
        using lanes::Real;
        int const n = b.size;  // read once: the stores below may alias it, as far as the compiler knows
        // The tangential part in two loops, the spring's advance (its turn) and then the cap: each
        // is a short chain of operations, so the processor overlaps many
        // lanes' square roots and divisions, where one loop's chain of two of each was the wait.
        for (int m = 0; m < n; m += lanes::width) {
            Real sx = lanes::load(b.sx + m), sy = lanes::load(b.sy + m), sz = lanes::load(b.sz + m);
            Tangential::advance(lanes::load(b.nx + m), lanes::load(b.ny + m), lanes::load(b.nz + m), lanes::load(b.vx + m),
                                lanes::load(b.vy + m), lanes::load(b.vz + m), dt, lanes::max(-lanes::load(b.gap + m), Real{}), sx,
                                sy, sz);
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
            Real const overlap = lanes::max(-gap, zero);
            auto const tc = columns<normalColumns, tangentialColumns>(b, m);
            Real sx = lanes::load(b.sx + m), sy = lanes::load(b.sy + m), sz = lanes::load(b.sz + m), fx, fy, fz, contactForce;
            contactBody(touching, overlap, rate, lanes::load(b.vx + m), lanes::load(b.vy + m), lanes::load(b.vz + m),
                        columns<0, normalColumns>(b, m), tc, compliance, contactForce, sx, sy, sz, fx, fy, fz);
            lanes::store(b.sx + m, sx);
            lanes::store(b.sy + m, sy);
            lanes::store(b.sz + m, sz);
            lanes::store(b.fx + m, fx);
            lanes::store(b.fy + m, fy);
            lanes::store(b.fz + m, fz);
            if constexpr (hasRolling) {
                auto& r = b.rolling;  // the torque on i, in and out; zero where the grains do not touch
                Real mx = lanes::load(r.mx + m), my = lanes::load(r.my + m), mz = lanes::load(r.mz + m);
                rolling.apply(lanes::load(b.nx + m), lanes::load(b.ny + m), lanes::load(b.nz + m), lanes::load(r.wx + m),
                              lanes::load(r.wy + m), lanes::load(r.wz + m), lanes::load(b.radiusI + m), lanes::load(b.radiusJ + m),
                              tangentialStiffness(overlap, tc), contactForce, dt, mx, my, mz);
                lanes::store(r.mx + m, lanes::select(touching, mx, zero));
                lanes::store(r.my + m, lanes::select(touching, my, zero));
                lanes::store(r.mz + m, lanes::select(touching, mz, zero));
            }
            Real normalForce = contactForce;
            if constexpr (hasCohesion) {
                // Forms (again) on contact, breaks beyond d_rupt; the forces act while it holds.
                auto const bridged = (gap <= 0.0) | ((lanes::load(b.bridged + m) != 0.0) & (gap <= cohesion.reach()));
                Real const capillary = cohesion(gap, columns<normalColumns + tangentialColumns, cohesionColumns>(b, m));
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
    /// beyond d_rupt loses its bridge and gets no force. A wet law's only. Batch: the pair loop's
    /// BridgeBatch.
    template <class Batch>
    void evaluateApart(Batch& b) const
        requires hasCohesion
    {
        using lanes::Real;
        int const n = b.size;
        for (int m = 0; m < n; m += lanes::width) {
            Real const gap = lanes::load(b.gap + m);
            Real const zero{};
            // 0 < g, or g = 0 where the scan's test of |r_ij|^2 rounds the other way (no contact force then either).
            auto const bridged = gap <= cohesion.reach();
            Real force = zero + cohesion(gap, columns<normalColumns + tangentialColumns, cohesionColumns>(b, m));
            if constexpr (hasViscous) {
                force = force + viscous(gap, lanes::load(b.separationRate + m), lanes::load(b.radiusI + m),
                                        lanes::load(b.radiusJ + m));
            }
            lanes::store(b.normalForce + m, lanes::select(bridged, force, zero));
            lanes::store(b.bridged + m, lanes::select(bridged, zero + 1.0, zero));
        }
    }

    /// The force on i for one pair, updating the pair's state (spring, bridge) for time step dt.
    PairForce operator()(PairGeometry const& g, PairKinematics const& k, PairState& s, double dt) const
        requires(!hasRolling)
    {
        return (*this)(g, k, s, dt, pairConstants(g.radiusI, g.radiusJ));
    }
    /// The same with the pair's constants given (pairConstants(R_i, R_j)): the same bits. A law
    /// with rolling resistance also updates the pair's rolling torque `rollingTorque` (the torque
    /// on i, PairForce::rollingTorque; its history, zero where the grains do not touch).
    PairForce operator()(PairGeometry const& g, PairKinematics const& k, PairState& s, double dt,
                         [[maybe_unused]] PairConstants const& constants) const
        requires(!hasRolling)
    {
        Eigen::Vector3d none = Eigen::Vector3d::Zero();
        return force(g, k, s, none, dt, constants);
    }
    PairForce operator()(PairGeometry const& g, PairKinematics const& k, PairState& s, Eigen::Vector3d& rollingTorque,
                         double dt) const {
        return force(g, k, s, rollingTorque, dt, pairConstants(g.radiusI, g.radiusJ));
    }
    PairForce operator()(PairGeometry const& g, PairKinematics const& k, PairState& s, Eigen::Vector3d& rollingTorque,
                         double dt, PairConstants const& constants) const {
        return force(g, k, s, rollingTorque, dt, constants);
    }

private:
    PairForce force(PairGeometry const& g, PairKinematics const& k, PairState& s, [[maybe_unused]] Eigen::Vector3d& rollingTorque,
                    double dt, [[maybe_unused]] PairConstants const& constants) const {
        PairForce f;
        if (g.gap < 0.0) {
            [[maybe_unused]] bool const wasTouching = s.contact != 0;
            s.contact = 1;
            Eigen::Vector3d const& n = g.normal;
            Eigen::Vector3d const& v = k.tangentialVelocity;
            double sx = s.tangentialSpring.x(), sy = s.tangentialSpring.y(), sz = s.tangentialSpring.z(), fx, fy, fz;
            Tangential::advance(n.x(), n.y(), n.z(), v.x(), v.y(), v.z(), dt, -g.gap, sx, sy, sz);
            auto const tc = columns<normalColumns, tangentialColumns>(constants);
            contactBody(true, -g.gap, k.separationRate, v.x(), v.y(), v.z(), columns<0, normalColumns>(constants), tc,
                        tangential.compliance(), f.contactForce, sx, sy, sz, fx, fy, fz);
            s.tangentialSpring = Eigen::Vector3d(sx, sy, sz);
            f.tangential = Eigen::Vector3d(fx, fy, fz);
            f.normal = f.contactForce;
            if constexpr (hasRolling) {
                if (!wasTouching) rollingTorque.setZero();  // a new contact starts without rolling history
                Eigen::Vector3d const& w = k.relativeSpin;
                double mx = rollingTorque.x(), my = rollingTorque.y(), mz = rollingTorque.z();
                rolling.apply(n.x(), n.y(), n.z(), w.x(), w.y(), w.z(), g.radiusI, g.radiusJ,
                              tangentialStiffness(-g.gap, tc), f.contactForce, dt, mx, my, mz);
                rollingTorque = Eigen::Vector3d(mx, my, mz);
                f.rollingTorque = rollingTorque;
            }
        } else {
            if (s.contact != 0) {
                s.tangentialSpring.setZero();  // docs/physics.md 3: when h = 0, delta_t = 0 and f_t = 0
                s.contact = 0;
            }
            if constexpr (hasRolling) rollingTorque.setZero();
        }
        if constexpr (hasCohesion) {
            if (g.gap <= 0.0) s.bridge = 1;                           // forms (again) on contact
            else if (g.gap > cohesion.reach()) s.bridge = 0;          // breaks beyond d_rupt
            if (s.bridge != 0) {
                f.normal += cohesion(g.gap, columns<normalColumns + tangentialColumns, cohesionColumns>(constants));
                if constexpr (hasViscous) f.normal += viscous(g.gap, k.separationRate, g.radiusI, g.radiusJ);
            }
        }
        return f;
    }
};

}  // namespace dem::contact
