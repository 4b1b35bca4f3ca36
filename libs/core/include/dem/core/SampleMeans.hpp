#pragma once
/// \file SampleMeans.hpp
/// The sample's scales for normalisation (docs/physics.md "Decisions" and 5): <d> and <m> are number
/// means over the mobile grains (fixed == 0); velocities go by sqrt(g <d>), forces by <m> g,
/// energies by <m> g <d> / 2; kappa = sigma_c <d> and the bridge defaults use the same <d>.

#include "dem/core/ParticleArrays.hpp"

namespace dem {

struct SampleMeans {
    Index mobileGrains = 0;   ///< grains with fixed == 0
    double meanDiameter = 0;  ///< <d> = mean of 2R over the mobile grains [m]
    double meanMass = 0;      ///< <m> = mean of p.mass over the mobile grains [kg] (0 if masses are unset)
};

/// The number means over the mobile grains of p. std::invalid_argument if p has no mobile grain.
SampleMeans sampleMeans(ParticleArrays const& p);

}  // namespace dem
