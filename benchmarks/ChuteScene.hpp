#pragma once
/// \file ChuteScene.hpp
/// The benchmark scene, built in code (no case files): the paper's full-size chute at 25 degrees.
/// About 19,600 mobile grains, radii uniform by volume in [0.4, 0.8] mm (number pdf ~ d^-3), on a
/// rough base of 1.6 mm fixed grains (25 x 25 on a jittered grid), in a periodic 28.6 mm box.
/// The grains are laid down one by one (each falls at a random (x, y) onto the pile and slides
/// down into a pocket, 0.1 nm at most above its supports, so that gravity makes the contacts (and
/// the wet law its bridges) within a few tens of steps. The pile is given a velocity profile down
/// the slope, 0.3 m/s at the base rising linearly to 0.5 m/s at the top, so that the list is
/// rebuilt from the displacements every few hundred steps as in the flow. The deposited pile is
/// not in equilibrium: it collapses into its pockets while it is sheared, and the dry contacts
/// open and close as in a collisional flow (about 0.01 contacts per grain at any instant, the
/// benchmark prints the count) while the wet grains stay bonded (about 0.9 contacts and 1.1
/// bridges per grain). A packed, settled, sheared state would take millions of steps to make;
/// the timed steps follow a few thousand steps of this one.

#include "dem/contact/Laws.hpp"
#include "dem/contact/PaperLaw.hpp"
#include "dem/solver/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace dem::bench {

// Table 1 of the paper (docs/physics.md 1) and the defaults of docs/physics.md "Decisions".
inline constexpr double kn = 1e6, kt = 8e5, gammaN = 0.5, gammaT = 0.5, mu = 0.4, rho = 2600.0, dt = 1.2e-7;
inline constexpr double meanDiameter = 1.0667e-3;
inline constexpr double alphaDegrees = 25.0;
inline constexpr double skin = 0.08e-3;  // 0.1 d_min, wetFlowSolver's default

using contact::paperLaw;  // the paper's law (libs/contact PaperLaw.hpp)

struct ChuteSpec {
    Index mobile = 19600;
    int baseCells = 25;          ///< base grains per side
    double period = 28.6e-3;     ///< box side [m]
    double baseRadius = 0.8e-3;
    double baseSpeed = 0.3;      ///< downslope speed at the bottom of the pile [m/s]
    double surfaceSpeed = 0.5;   ///< downslope speed at the top of the pile [m/s]
    double agitation = 0.0;      ///< random velocity, each component [m/s]
    unsigned seed = 2026;
};

/// Radius with a number pdf ~ r^-3 on [rMin, rMax] (uniform by volume).
inline double radiusUniformByVolume(double u, double rMin, double rMax) {
    double const a = 1.0 / (rMin * rMin), b = 1.0 / (rMax * rMax);
    return 1.0 / std::sqrt(a - u * (a - b));
}

inline solver::Scene chuteScene(ChuteSpec const& spec = {}) {
    std::mt19937_64 rng(spec.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 1.0);
    solver::Scene scene;
    scene.box.periodX = scene.box.periodY = spec.period;
    scene.gravity = boundary::Gravity::inclined(9.81, alphaDegrees);
    auto& p = scene.particles;
    Box const& box = scene.box;
    Index const base = static_cast<Index>(spec.baseCells) * spec.baseCells;
    p.resize(base + spec.mobile);

    // Columns of a 2D bin grid for the deposition (bins at least one largest diameter wide).
    int const bins = std::max(1, static_cast<int>(spec.period / (2.0 * spec.baseRadius)));
    double const binWidth = spec.period / bins;
    int const layers = 400;  // 3D bins up to 0.64 m high
    std::vector<std::vector<Index>> column(static_cast<std::size_t>(bins * bins * layers));
    auto binOf = [&](double v) { return std::clamp(static_cast<int>(v / binWidth), 0, bins - 1); };
    auto layerOf = [&](double v) { return std::clamp(static_cast<int>(v / binWidth), 0, layers - 1); };
    auto add = [&](Index i) {
        column[static_cast<std::size_t>((layerOf(p.position(2, i)) * bins + binOf(p.position(1, i))) * bins +
                                        binOf(p.position(0, i)))]
            .push_back(i);
    };

    double const spacing = spec.period / spec.baseCells;
    Index i = 0;
    for (int cx = 0; cx < spec.baseCells; ++cx) {
        for (int cy = 0; cy < spec.baseCells; ++cy, ++i) {
            p.position.col(i) = Eigen::Vector3d((cx + 0.5 + 0.2 * (unit(rng) - 0.5)) * spacing,
                                                (cy + 0.5 + 0.2 * (unit(rng) - 0.5)) * spacing,
                                                0.25 * spec.baseRadius * unit(rng));
            p.radius[i] = spec.baseRadius;
            p.fixed[static_cast<std::size_t>(i)] = 1;
            add(i);
        }
    }
    double top = 0.0;
    for (; i < p.size(); ++i) {
        double const r = radiusUniformByVolume(unit(rng), 0.4e-3, 0.8e-3);
        double x = spec.period * unit(rng), y = spec.period * unit(rng);
        // Drop onto the pile, then slide down into a pocket: step down, project out of every
        // overlapping grain (a few sweeps), until a step gains almost nothing.
        Eigen::Vector3d c(x, y, 0.0);
        auto near = [&](auto&& visit, int zLo, int zHi) {
            int const bx = binOf(box.wrap(c).x()), by = binOf(box.wrap(c).y());
            for (int bz = std::max(0, zLo); bz <= std::min(layers - 1, zHi); ++bz) {
                for (int dy = -1; dy <= 1; ++dy) {
                    for (int dx = -1; dx <= 1; ++dx) {
                        for (Index k : column[static_cast<std::size_t>((bz * bins + (by + dy + bins) % bins) * bins +
                                                                       (bx + dx + bins) % bins)]) visit(k);
                    }
                }
            }
        };
        auto around = [&](auto&& visit) { int const l = layerOf(c.z()); near(visit, l - 1, l + 1); };
        double z = r;  // never below the floor
        near([&](Index k) {
            Eigen::Vector3d const d = box.minimumImage(c - p.position.col(k));
            double const reach = r + p.radius[k];
            double const flat2 = d.x() * d.x() + d.y() * d.y();
            if (flat2 < reach * reach) z = std::max(z, p.position(2, k) + std::sqrt(reach * reach - flat2));
        }, 0, layers - 1);
        c.z() = z;
        for (int iteration = 0; iteration < 60; ++iteration) {
            double const before = c.z();
            c.z() -= 0.1 * r;
            for (int sweep = 0; sweep < 6; ++sweep) {
                around([&](Index k) {
                    Eigen::Vector3d const d = box.minimumImage(c - p.position.col(k));
                    double const reach = r + p.radius[k];
                    double const n2 = d.squaredNorm();
                    if (n2 < reach * reach && n2 > 0.0) c += d * (reach / std::sqrt(n2) - 1.0);
                });
                c.z() = std::max(c.z(), r);
            }
            if (before - c.z() < 1e-3 * r) break;
        }
        // No overlap left: rise out of any the sweeps did not resolve.
        for (;;) {
            double worst = 0.0;
            around([&](Index k) {
                Eigen::Vector3d const d = box.minimumImage(c - p.position.col(k));
                worst = std::max(worst, r + p.radius[k] - d.norm());
            });
            if (worst <= 1e-12) break;
            c.z() += worst + 1e-12;
        }
        c.z() += 1e-10 * unit(rng);  // all but touching: gravity closes the gaps within a few tens of steps
        c = box.wrap(c);
        x = c.x();
        y = c.y();
        z = c.z();
        p.position.col(i) = Eigen::Vector3d(x, y, z);
        p.radius[i] = r;
        add(i);
        top = std::max(top, z);
    }
    for (Index k = 0; k < p.size(); ++k) {
        p.id[static_cast<std::size_t>(k)] = k + 1;
        if (p.fixed[static_cast<std::size_t>(k)] != 0) continue;
        double const height = std::clamp(p.position(2, k) / top, 0.0, 1.0);
        p.velocity.col(k) = Eigen::Vector3d(spec.baseSpeed + (spec.surfaceSpeed - spec.baseSpeed) * height + spec.agitation * noise(rng),
                                            spec.agitation * noise(rng), spec.agitation * noise(rng));
    }
    p.setDensity(rho);
    return scene;
}

}  // namespace dem::bench
