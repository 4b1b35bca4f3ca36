#pragma once
/// \file ForcePdfSettings.hpp
/// system/forcePdfDict: the bins of the force PDFs. Forces are in units of <m> g; every key is
/// optional.
///
///     bins             50;           // bins per histogram: the tangential force, and each sign
///                                    //   of the normal force (>= 1)
///     binning          linear;       // linear | logarithmic
///     normalRange      (-20 100);    // f_n from min (<= 0) to max (>= 0): tensile bins over
///                                    //   [min, 0], compressive over [0, max]
///                                    //   (default: the largest tensile and compressive forces)
///     tangentialRange  (0 200);      // |f_t| from min (>= 0) to max (default: 0 to the largest)
///     smallestForce    1e-3;         // logarithmic only: the smallest magnitude binned
///                                    //   (default: the smallest non-zero magnitude of each kind)
///
/// With logarithmic bins the tensile and compressive forces are binned by magnitude from
/// smallestForce to their largest; a positive tangentialRange min replaces smallestForce for
/// the tangential force.

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/Histogram.hpp"

#include <iosfwd>
#include <optional>

namespace dem::post {

struct ForcePdfSettings {
    int bins = 50;
    Binning binning = Binning::linear;
    std::optional<double> normalMin;        ///< <= 0
    std::optional<double> normalMax;        ///< >= 0
    std::optional<double> tangentialMin;    ///< >= 0
    std::optional<double> tangentialMax;    ///< > tangentialMin
    std::optional<double> smallestForce;    ///< > 0
};

/// Reads the dictionary with range checks (file:line) and warns on `log` about unknown keywords.
ForcePdfSettings readForcePdfSettings(caseio::Dictionary const& dict, std::ostream& log);

}  // namespace dem::post
