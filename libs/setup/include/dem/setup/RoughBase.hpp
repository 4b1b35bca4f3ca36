#pragma once
/// \file RoughBase.hpp

#include "dem/core/ParticleArrays.hpp"
#include "dem/setup/Random.hpp"

namespace dem::setup {

/// A rough base of glued (fixed) monodisperse grains of diameter d, a random dense monolayer in the
/// periodic cell [0, Lx) x [0, Ly) with centres at z = d/2: a triangular lattice a little looser
/// than touching (columns `spacing` d apart, as many rows as fit without overlap, both adjusted to
/// fit the period exactly), each grain moved by a random offset of at most `jitter` d in x and y,
/// never overlapping a neighbour. With spacing 1.05 and jitter up to (spacing - 1)/2, the widest
/// hole, the circumcircle of a lattice triangle less the grains, stays below 0.32 d for periods of
/// several grains. Ids start at firstId.
ParticleArrays roughBase(double periodX, double periodY, double diameter, double spacing, double jitter, Random& random,
                         GrainId firstId);

/// The diameter of the widest hole of a base: the largest circle in the plane of the centres that
/// touches no grain, found on a grid of `samples` x `samples` points of the periodic cell [m].
double widestHole(ParticleArrays const& base, double periodX, double periodY, int samples = 100);

}  // namespace dem::setup
