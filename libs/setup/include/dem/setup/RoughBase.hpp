#pragma once
/// \file RoughBase.hpp

#include "dem/core/ParticleArrays.hpp"
#include "dem/setup/Random.hpp"

namespace dem::setup {

/// A rough base of glued (fixed) monodisperse grains of diameter d, a random dense monolayer in the
/// periodic cell [0, Lx) x [0, Ly) with centres at z = d/2: a triangular lattice a little looser
/// than touching (spacing `spacing` d, rows adjusted to fit the period exactly), each grain moved by
/// a random offset of at most `jitter` d in x and y, never overlapping a neighbour. With spacing
/// 1.05 and jitter up to (spacing - 1)/2, the widest hole, the circumcircle of a lattice triangle
/// less the grains, stays below 0.32 d. Ids start at firstId.
ParticleArrays roughBase(double periodX, double periodY, double diameter, double spacing, double jitter, Random& random,
                         GrainId firstId);

}  // namespace dem::setup
