#pragma once
/// \file PackingRun.hpp
/// packGenerator's work (paper section 2.2, first part): nGrains grains with diameters uniform by
/// volume on [dMin, dMax], placed at random without overlap in a box, then compacted isotropically
/// without gravity by six frictionless walls that a servo-control holds at confiningStress, until
/// the wall stresses are within stressTolerance of the target and the kinetic energy has decayed.
/// Writes constant/packing/particles.vtp and constant/packing/packingReport.

#include "dem/caseio/CaseDirectory.hpp"

#include <iosfwd>

namespace dem::app {

struct PackingOptions {
    bool overwrite = false;  ///< replace an existing constant/packing
    bool quiet = false;      ///< no progress lines
};

/// Reads and checks system/packGeneratorDict as runPackGenerator does (InputError, warnings on
/// `log`), without running anything: caseDict's check of an edit.
void checkPackGeneratorDict(caseio::CaseDirectory const& run, std::ostream& log);

/// Exit status: 0 done, 3 numerical failure; InputError propagates.

int runPackGenerator(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, PackingOptions const& options);

}  // namespace dem::app
