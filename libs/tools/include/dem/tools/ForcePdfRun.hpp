#pragma once
/// \file ForcePdfRun.hpp
/// forcePdf's work (docs/user/forcePdf.md): the PDFs of the normal (compressive, tensile) and
/// tangential contact forces, normalised by <m> g, in the solid-like and fluid-like regions of each
/// selected time folder (or pooled over them, -average). The regions of a time come from
/// postProcessing/layerProfile/<time>/regions when layerProfile wrote it, else they are found as
/// layerProfile finds them. Every selected time folder is read before anything is written.

#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/TimeSelection.hpp"

#include <iosfwd>

namespace dem::tools {

struct ForcePdfOptions {
    caseio::TimeSelection times = caseio::TimeSelection::all();
    bool average = false;  ///< -average
    bool plot = false;     ///< -plot
};

/// Returns 0; InputError for bad input (nothing written then).
int runForcePdf(caseio::CaseDirectory const& run, ForcePdfOptions const& options, std::ostream& log);

}  // namespace dem::tools
