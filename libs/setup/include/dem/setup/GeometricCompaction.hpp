#pragma once
/// \file GeometricCompaction.hpp
/// The dense geometric start of packGenerator (an honest shortcut before the DEM compaction,
/// issue 4): the grains of a loose random placement are inflated together, and after each
/// inflation their overlaps (with each other and with the six walls of the box) are removed by a
/// purely geometric projection, until the inflation no longer relaxes (jamming of frictionless
/// spheres) or a target packing fraction is reached. Then the configuration is scaled back so the
/// grains keep their true diameters in a smaller box, and stretched by (1 + overlapTolerance) so
/// that no overlap is left (the DEM compaction starts without stored elastic energy). No dynamics, no material: it only finds a
/// dense, nearly overlap-free arrangement that the servo-controlled DEM compaction then brings to
/// the confining stress and to equilibrium.

#include "dem/core/ParticleArrays.hpp"

#include <Eigen/Core>

#include <functional>

namespace dem::setup {

struct GeometricCompactionResult {
    double packingFraction = 0.0;  ///< solid volume over the final box volume
    double largestOverlap = 0.0;   ///< largest remaining overlap over d_min
    int inflations = 0;            ///< accepted inflation steps
    int projections = 0;           ///< overlap-removal sweeps in all
    bool jammed = false;           ///< stopped because inflation no longer relaxed
};

/// Called after each accepted inflation with the packing fraction reached (for progress lines).
using GeometricProgress = std::function<void(GeometricCompactionResult const&)>;

/// Compact p inside the box [lower, upper] (both updated: the box shrinks about `lower`).
/// overlapTolerance: the largest overlap over d_min accepted after a projection.
GeometricCompactionResult compactGeometrically(ParticleArrays& p, Eigen::Vector3d const& lower, Eigen::Vector3d& upper,
                                               double targetFraction, double overlapTolerance = 1e-4,
                                               GeometricProgress const& progress = {});

}  // namespace dem::setup
