#pragma once
/// \file SceneIO.hpp
/// A time folder into a solver::Scene, and a solver::Frame into a new time folder, whole or not at
/// all (written under a temporary name, then renamed), with the .pvd collections kept current.

#include "dem/app/CaseSettings.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/solver/Scene.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <iosfwd>
#include <string>

namespace dem::app {

/// Read <folder>/particles.vtp and, where present, <folder>/contacts.vtp (the restart history).
/// Checks that every pair names two grains of the particles file. Masses are not set.
/// With `whole` false (one subdomain's folder of a decomposed case), the checks that need the
/// whole scene (grains at all, mobile ones, pairs of known grains: checkHistory) are left to the
/// caller, who makes them on the subdomains' scenes put together.
solver::Scene readScene(caseio::TimeFolder const& folder, Box const& box, std::ostream& log, bool whole = true);

/// InputError "<label>: ..." unless every pair of the scene's history joins two of its grains
/// with a spring shorter than their two diameters.
void checkHistory(solver::Scene const& scene, std::string const& label);

/// InputError "<label>: pair k names grain g, which is not in particles.vtp" unless every pair of
/// `history` joins two grains of `grains`.
void requirePairsOfGrains(ContactArrays const& history, ParticleArrays const& grains, std::string const& label);

/// Grain i of `from` into place j of `to`: every field, its mass and inverses included.
void copyGrain(ParticleArrays const& from, Index i, ParticleArrays& to, Index j);
/// Pair i of `from` into place j of `to`: every field of contacts.vtp.
void copyPair(ContactArrays const& from, Index i, ContactArrays& to, Index j);

/// Writes each frame as a time folder of the case.
class TimeFolderWriter {
public:
    TimeFolderWriter(caseio::CaseDirectory const& run, ControlSettings const& control);

    void operator()(solver::Frame const& frame);

    /// Name of the last time folder written (empty before the first).
    std::string const& lastWritten() const { return lastWritten_; }

    /// A name for time t with timePrecision significant digits, more where needed (as OpenFOAM
    /// adds them): where another time folder has the name, or where the name's value would be
    /// half a time step (deltaT) or more from t, so that the names of the steps sort as the steps.
    std::string uniqueName(double t) const;

private:
    caseio::CaseDirectory const& run_;
    ControlSettings control_;
    std::string lastWritten_;
};

/// Rewrite particles.pvd and contacts.pvd from the case's time folders, and a parallel run's
/// frames (parallel/<time>/particles.pvtp, contacts.pvtp) at the times that have no time folder.
void updateCollections(caseio::CaseDirectory const& run);

}  // namespace dem::app
