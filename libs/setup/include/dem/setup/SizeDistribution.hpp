#pragma once
/// \file SizeDistribution.hpp

#include "dem/setup/Random.hpp"

#include <vector>

namespace dem::setup {

/// Diameters "uniform by particle volume fraction" on [dMin, dMax] (paper section 2.2): the volume
/// in each size class is the same, so the number density is p(d) ~ d^-3 (docs/physics.md section 1).
/// Drawn by inverting the number CDF F(d) = (dMin^-2 - d^-2) / (dMin^-2 - dMax^-2):
///   d = (dMin^-2 - u (dMin^-2 - dMax^-2))^(-1/2),  u uniform on [0, 1).
std::vector<double> volumeUniformDiameters(std::size_t count, double dMin, double dMax, Random& random);

/// The volume-weighted CDF of that law: the fraction of solid volume in grains smaller than d,
/// (d - dMin) / (dMax - dMin) (the Kolmogorov-Smirnov reference of the tests).
double volumeFractionBelow(double d, double dMin, double dMax);

}  // namespace dem::setup
