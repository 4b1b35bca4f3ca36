#pragma once
/// \file Scene.hpp
/// Everything a run starts from: the grains, the domain, gravity, the contact history and the
/// clock. The solver knows no file format: the application fills a Scene from the case.

#include "dem/boundary/Gravity.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"

namespace dem::solver {

struct Scene {
    ParticleArrays particles;
    Box box;
    boundary::Gravity gravity;
    ContactArrays history;      ///< springs and bridges to restore (restart), may be empty
    bool hasForces = false;     ///< particles.force/torque hold F_n (a restart), else they are computed
    Index step = 0;             ///< the step number of this state
    /// The clock: t(step) = originTime + (step - originStep) dt. Kept through restarts so that a
    /// restarted run computes exactly the times of the uninterrupted one.
    double originTime = 0.0;
    Index originStep = 0;

    double timeAt(Index s, double dt) const { return originTime + static_cast<double>(s - originStep) * dt; }
};

}  // namespace dem::solver
