#include "dem/setup/GeometricCompaction.hpp"

#include "dem/core/Box.hpp"
#include "dem/neighbour/VerletList.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dem::setup {

namespace {

/// One Gauss-Seidel sweep: every overlapping pair is pushed apart along its normal at once, each
/// grain by its partner's share of the overlap (r_j / (r_i + r_j): big grains move less), and
/// every grain out of the walls. Returns the largest overlap met during the sweep [m].
double projectionSweep(ParticleArrays& p, neighbour::VerletList const& list, Eigen::VectorXd const& radius,
                       Eigen::Vector3d const& lower, Eigen::Vector3d const& upper) {
    double worst = 0.0;
    list.forEachPair([&](Index i, Index j, std::size_t) {
        Eigen::Vector3d const d = p.position.col(i) - p.position.col(j);
        double const touching = radius[i] + radius[j];
        double const dist2 = d.squaredNorm();
        if (dist2 >= touching * touching) return;
        double const dist = std::sqrt(dist2);
        double const overlap = touching - dist;
        worst = std::max(worst, overlap);
        Eigen::Vector3d const n = dist > 0.0 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitZ();
        p.position.col(i) += (radius[j] / touching * overlap) * n;
        p.position.col(j) -= (radius[i] / touching * overlap) * n;
    });
    for (Index i = 0; i < p.size(); ++i) {
        for (int a = 0; a < 3; ++a) {
            double const below = lower[a] + radius[i] - p.position(a, i);
            double const above = p.position(a, i) + radius[i] - upper[a];
            if (below > 0.0) p.position(a, i) += below;
            if (above > 0.0) p.position(a, i) -= above;
            worst = std::max({worst, below, above});
        }
    }
    return worst;
}

}  // namespace

GeometricCompactionResult compactGeometrically(ParticleArrays& p, Eigen::Vector3d const& lower, Eigen::Vector3d& upper,
                                               double targetFraction, double overlapTolerance,
                                               GeometricProgress const& progress) {
    GeometricCompactionResult result;
    if (p.empty()) return result;
    double solid = 0.0;
    for (Index i = 0; i < p.size(); ++i) solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
    double const volume = (upper - lower).prod();
    double const dMin = 2.0 * p.radius.minCoeff();
    double const tolerance = overlapTolerance * dMin;
    Box const open{};

    // Inflate by `scale` (radii x scale inside the fixed box), relax, accept or back off.
    double scale = 1.0;
    double growth = 0.02;
    Eigen::VectorXd radius = p.radius;
    neighbour::VerletList list(0.0, 0.1 * dMin);
    int const maxSweeps = 400;
    while (growth > 1e-5) {
        double const trial = scale * (1.0 + growth);
        if (solid * trial * trial * trial / volume > targetFraction) {
            growth *= 0.5;
            if (solid * scale * scale * scale / volume >= targetFraction * (1.0 - 1e-4)) break;
            continue;
        }
        Eigen::Matrix3Xd const saved = p.position;
        radius = trial * p.radius;
        ParticleArrays inflated = p;
        inflated.radius = radius;
        bool relaxed = false;
        list.build(inflated, open);  // the radii changed: a fresh list for them
        for (int sweep = 0; sweep < maxSweeps; ++sweep) {
            if (list.needsRebuild(inflated, open)) list.build(inflated, open);
            double const worst = projectionSweep(inflated, list, radius, lower, upper);
            ++result.projections;
            if (worst <= tolerance) {
                relaxed = true;
                break;
            }
        }
        if (relaxed) {
            p.position = inflated.position;
            scale = trial;
            ++result.inflations;
            if (progress) {
                result.packingFraction = solid * scale * scale * scale / volume;
                progress(result);
            }
            growth = std::min(0.02, growth * 1.5);
        } else {
            p.position = saved;
            list = neighbour::VerletList(0.0, 0.1 * dMin);
            growth *= 0.5;
            result.jammed = true;
        }
    }
    // Scale back about `lower`: true radii in a box smaller by 1/scale, stretched by a further
    // (1 + overlapTolerance) so that every remaining overlap (at most overlapTolerance d_min, less
    // than overlapTolerance (R_i + R_j)) opens: the DEM starts without stored elastic energy.
    double const stretch = (1.0 + overlapTolerance) / scale;
    for (Index i = 0; i < p.size(); ++i) p.position.col(i) = lower + (p.position.col(i) - lower) * stretch;
    upper = lower + (upper - lower) * stretch;
    result.packingFraction = solid / (upper - lower).prod();
    // Largest remaining overlap with the true radii.
    list = neighbour::VerletList(0.0, 0.1 * dMin);
    list.build(p, open);
    double worst = 0.0;
    list.forEachPair([&](Index i, Index j, std::size_t) {
        worst = std::max(worst, p.radius[i] + p.radius[j] - (p.position.col(i) - p.position.col(j)).norm());
    });
    result.largestOverlap = worst / dMin;
    return result;
}

}  // namespace dem::setup
