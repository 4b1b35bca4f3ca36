#pragma once
/// \file Decomposition.hpp
/// Cutting a case into subdomains and putting it back together, as OpenFOAM's decomposePar and
/// reconstructPar do (docs/user/decomposeCase.md, docs/user/reconstructCase.md).
///
/// `method simple` cuts the box into n_x x n_y slabs across the flow and along it (the chute is
/// periodic in x and y; z is never cut): subdomain k = i + n_x j holds the grains, mobile and
/// fixed, whose wrapped position lies in column i and row j. A contact's history (spring, bridge)
/// has one owner: the subdomain of the pair's grain with the smaller id.

#include "dem/app/CaseSettings.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/TimeSelection.hpp"
#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <array>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace dem::app {

struct Decomposition {
    int subdomains = 1;
    std::array<int, 2> n{1, 1};        ///< cuts along x and y
    std::array<double, 2> lower{};     ///< where the first column and row start [m]
    std::array<double, 2> width{};     ///< a column's and a row's width [m]

    /// The subdomain of a position (wrapped into the periodic box).
    int of(Eigen::Vector3d const& wrapped) const;

    /// The subdomains other than its own within `reach` of a position (wrapped) in x and y,
    /// across periodic seams where `box` has them: those that need the grain as a ghost.
    std::vector<int> within(Eigen::Vector3d const& wrapped, Box const& box, double reach) const;

    /// Subdomain k's region along direction d (0: x, 1: y), [lower, upper).
    std::pair<double, double> span(int k, int d) const;

    /// The subdomains other than k whose regions come within `reach` of k's in the directions
    /// that are cut, across periodic seams: those a parallel run's rank k exchanges with.
    std::vector<int> neighboursOf(int k, Box const& box, double reach) const;
};

/// What a parallel run would exchange: for each subdomain, its own grains, the ghost grains it
/// needs (other subdomains' grains within the interaction range plus skin of its region) and the
/// subdomains they come from.
struct GhostCounts {
    std::vector<Index> own;
    std::vector<Index> ghosts;
    std::vector<int> sources;
};
GhostCounts countGhosts(Decomposition const& cut, ParticleArrays const& grains, Box const& box, double reach);

/// system/decomposeParDict: `numberOfSubdomains N; method simple; n (nx ny 1);` (n may also sit in
/// a `simpleCoeffs { }` sub-dictionary, as OpenFOAM writes it). The cut spans the period in a
/// periodic direction and the grains' extent in an open one. InputError where N is not nx ny,
/// where z is cut, or where a subdomain is narrower than `reach` (the interaction range plus the
/// Verlet skin), which a ghost exchange with the neighbours alone could not cover.
Decomposition readDecomposition(caseio::CaseDirectory const& run, Box const& box, ParticleArrays const& grains,
                                double reach, std::ostream& log);

/// The interaction range plus the skin of a case: 2 R_max + d_rupt (wet, from
/// constant/capillaryProperties) + the Verlet skin of `control`.
double interactionReach(caseio::CaseDirectory const& run, ControlSettings const& control, ParticleArrays const& grains);

/// processor<k>/ of the case.
std::filesystem::path processorDir(caseio::CaseDirectory const& run, int k);

struct DecomposeOptions {
    caseio::TimeSelection times = caseio::TimeSelection::latest();
    bool force = false;  ///< replace existing processor folders
};

/// decomposeCase: writes processor0/ ... processorN-1/, each with the selected time folders of its
/// own grains and contact history (particles.vtp, contacts.vtp, the field data of the original
/// frame) and constant/decomposition (its place in the cut). Nothing is written unless every
/// selected folder reads and every check passes; existing processor folders need `force`.
int runDecomposeCase(caseio::CaseDirectory const& run, std::ostream& log, DecomposeOptions const& options);

/// reconstructCase: merges the processor folders' selected times (default: all of processor0's)
/// into time folders of the serial layout, grains sorted by id and every pair once, and brings the
/// .pvd collections up to date. InputError where a processor folder is missing, lacks a time, or
/// two of them hold the same grain or pair.
int runReconstructCase(caseio::CaseDirectory const& run, std::ostream& log, caseio::TimeSelection const& times);

}  // namespace dem::app
