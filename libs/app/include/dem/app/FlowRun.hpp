#pragma once
/// \file FlowRun.hpp
/// wetFlowSolver's work: read the case, start from the latest (or the start) time folder, run to
/// endTime writing time folders, energy.dat and a progress line. The main only parses arguments.

#include "dem/caseio/CaseDirectory.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace dem::app {

class Parallel;

struct FlowRunOptions {
    bool quiet = false;  ///< no progress lines (tests)
    /// Realization K >= 1 of an ensemble (0: none): each mobile grain's start velocity, component
    /// by component, times 1 + 1e-12 u, u uniform in [-1, 1) from seed K. The flow's chaos makes of
    /// it another realization of the same start; for a restart of that realization leave it out.
    long long perturb = 0;
    /// wetFlowSolver -parallel: this process is one rank of a decomposed run (decomposeCase's
    /// processor folders); null for a serial run.
    Parallel* parallel = nullptr;
};

/// Exit status: 0 done, 3 numerical failure (message on err). InputError propagates (in a parallel
/// run from the lowest rank that failed; the others throw PeerFailure).
/// The columns of postProcessing/energy/energy.dat, as wetFlowSolver writes them.
std::vector<std::string> energyColumns();

int runFlowSolver(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, FlowRunOptions const& options = {});

}  // namespace dem::app
