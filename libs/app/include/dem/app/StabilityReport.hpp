#pragma once
/// \file StabilityReport.hpp
/// What wetFlowSolver prints at start: the collision times of the sample's extreme pairs, dt / t_c
/// and the explicit stability limits of docs/physics.md section 6, with a warning when dt is beyond a
/// safe fraction of the binding one.

#include "dem/app/CaseSettings.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace dem::app {

struct PairStability {
    std::string name;          ///< e.g. "small-small (0.8 mm, 0.8 mm)"
    double effectiveMass;      ///< [kg]
    double contactTime;        ///< clamped t_c' [s]
    double restitution;        ///< clamped e'
    double bindingLimit;       ///< the smallest explicit limit [s]
    std::string bindingName;   ///< which constraint binds
};

struct StabilityReport {
    std::vector<PairStability> pairs;
    double smallestContactTime = 0.0;  ///< [s]
    double bindingLimit = 0.0;         ///< [s]
    bool safe = true;                  ///< dt <= safeFraction * bindingLimit
};

/// Analyse the extreme pairs of p (small-small, small-large, large-large, small on a fixed grain)
/// and print the table to log. Rho must already be set in p.mass. A Hertz contact stiffens as it
/// overlaps: its limits are taken at the largest overlap the run accepts, `maxOverlap` of the
/// smaller radius (system/controlDict maxOverlap), its collision time at the impact speed that
/// reaches that overlap.
StabilityReport reportStability(ParticleArrays const& p, GranularProperties const& g, CapillaryProperties const& c,
                                double dt, std::ostream& log, double safeFraction = 0.5, double maxOverlap = 0.05);

}  // namespace dem::app
