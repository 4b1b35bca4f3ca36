#pragma once
/// \file BaseGlueRun.hpp
/// baseGlue's work (paper section 2.2, second part): the compacted box of constant/packing becomes
/// the flow sample. Its lateral walls become periodic boundaries with the box's lengths, its bottom
/// wall a rough base of glued monodisperse grains (fixed 1), and the sample settles under gravity
/// perpendicular to the base until its kinetic energy per grain falls below a threshold. Writes
/// constant/domain and 0/ (particles and contacts, springs and bridges, ready for wetFlowSolver).

#include "dem/caseio/CaseDirectory.hpp"

#include <iosfwd>

namespace dem::app {

struct BaseGlueOptions {
    bool overwrite = false;  ///< replace an existing 0/ and constant/domain
    bool quiet = false;
};

/// Reads and checks system/baseGlueDict as runBaseGlue does (InputError, warnings on `log`), without
/// running anything: caseDict's check of an edit.
void checkBaseGlueDict(caseio::CaseDirectory const& run, std::ostream& log);

/// Exit status: 0 done, 3 numerical failure or no settling; InputError propagates.
int runBaseGlue(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, BaseGlueOptions const& options);

}  // namespace dem::app
