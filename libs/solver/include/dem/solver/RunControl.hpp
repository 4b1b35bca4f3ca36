#pragma once
/// \file RunControl.hpp

#include "dem/core/ParticleArrays.hpp"
#include "dem/integrate/VelocityVerlet.hpp"

#include <string>

namespace dem::solver {

/// How a run proceeds (system/controlDict, converted to steps by the application).
struct RunControl {
    double deltaT = 0.0;          ///< [s]
    Index endStep = 0;            ///< the last step to reach
    Index writeEvery = 0;         ///< write a frame when step % writeEvery == 0 (0: never)
    /// [s] (writeControl runTime), where > 0 instead of writeEvery: a frame at the step nearest each
    /// multiple of it in simulated time, so that the frames' times do not drift where it is no
    /// whole number of steps, and keep their place through restarts and changes of deltaT.
    double writeTimeInterval = 0.0;
    Index energyEvery = 0;        ///< an energy sample when step % energyEvery == 0 (0: never)
    double progressSeconds = 5.0; ///< wall-clock seconds between progress lines
    integrate::DampingVelocity dampingVelocity = integrate::DampingVelocity::predicted;
    double skin = 0.0;            ///< Verlet skin [m]
    // Failure checks (docs/physics.md section 6; robustness): a run that breaks stops, with a reason.
    double maxOverlapRatio = 0.05;   ///< largest allowed overlap over the smaller radius
    double maxStepTravel = 0.02;     ///< largest allowed |v| dt over the smallest radius
    double maxEnergyGain = 2.0;      ///< largest kinetic energy created beyond gravity's work, in N <m> g <d>/2 (0: off)
    Index checkEvery = 100;          ///< steps between the finiteness and speed checks
    /// For the failure messages: the dictionary that sets deltaT, and whether the three limits
    /// above are its keywords (wetFlowSolver's controlDict) or fixed by the application.
    std::string settingsFile = "system/controlDict";
    bool limitsAreKeywords = true;
};

}  // namespace dem::solver
