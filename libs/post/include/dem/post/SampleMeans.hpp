#pragma once
/// \file SampleMeans.hpp
/// The sample's scales for normalisation (docs/physics.md "Decisions" and 5): <d> and <m> are number
/// means over the mobile grains (fixed == 0); velocities go by sqrt(g <d>), forces by <m> g,
/// energies by <m> g <d> / 2.

#include "dem/core/ParticleArrays.hpp"
#include "dem/core/SampleMeans.hpp"

namespace dem::post {

using dem::SampleMeans;
using dem::sampleMeans;

/// sqrt(g <d>), the velocity unit [m/s].
double velocityUnit(double gravity, SampleMeans const& means);

/// <m> g, the force unit [N].
double forceUnit(double gravity, SampleMeans const& means);

/// The mean translational kinetic energy per mobile grain, <m v^2 / 2>, divided by
/// <m> g <d> / 2 (the normalisation of energy.dat's normalizedKE; the paper's Fig. 3a).
double normalizedKineticEnergy(ParticleArrays const& p, double gravity);

}  // namespace dem::post
