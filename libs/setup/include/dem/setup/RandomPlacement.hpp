#pragma once
/// \file RandomPlacement.hpp

#include "dem/core/ParticleArrays.hpp"
#include "dem/setup/Random.hpp"

#include <Eigen/Core>

#include <vector>

namespace dem::setup {

/// Random sequential addition: each sphere, the largest first, at a uniformly random position
/// inside the box [lower, upper] (wholly inside it) that overlaps no sphere placed before.
/// Ids are 0, 1, 2, ... in the order of `diameters`. Throws std::runtime_error when a sphere finds
/// no free place in maxAttempts tries (the box is too small for a loose placement).
ParticleArrays randomPlacement(std::vector<double> const& diameters, Eigen::Vector3d const& lower,
                               Eigen::Vector3d const& upper, Random& random, int maxAttempts = 20000);

}  // namespace dem::setup
