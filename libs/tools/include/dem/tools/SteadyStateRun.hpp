#pragma once
/// \file SteadyStateRun.hpp
/// steadyState's work (docs/user/steadyState.md): when the mean kinetic energy of
/// postProcessing/energy/energy.dat and the plug boundary of layerProfile -timeSeries stopped
/// drifting, window by window (system/steadyStateDict -> postProcessing/steadyState/windows.dat,
/// report). Reads everything before it writes anything.

#include "dem/caseio/CaseDirectory.hpp"

#include <iosfwd>

namespace dem::tools {

struct SteadyStateOptions {
    bool plot = false;  ///< -plot
};

/// Returns 0; InputError for bad input (nothing written then).
int runSteadyState(caseio::CaseDirectory const& run, SteadyStateOptions const& options, std::ostream& log);

}  // namespace dem::tools
