#include "dem/post/ForcePdfSettings.hpp"

#include <ostream>
#include <string>

namespace dem::post {

using caseio::Range;

namespace {

/// A `(min max)` entry with min < max.
std::pair<double, double> range(caseio::Dictionary const& d, std::string const& key) {
    auto const values = d.scalarList(key);
    if (values.size() != 2) {
        throw d.errorAt(key, "'" + key + "' needs two numbers (min max), found " + d.valueText(key));
    }
    if (!(values[0] < values[1])) {
        throw d.errorAt(key, "'" + key + "' needs min < max, found " + d.valueText(key));
    }
    return {values[0], values[1]};
}

}  // namespace

ForcePdfSettings readForcePdfSettings(caseio::Dictionary const& d, std::ostream& log) {
    ForcePdfSettings s;
    s.bins = static_cast<int>(d.integerOr("bins", s.bins, Range::closed(1, 1000000)));
    s.binning = d.choiceOr("binning", "linear", {"linear", "logarithmic"}) == "logarithmic" ? Binning::logarithmic
                                                                                            : Binning::linear;
    if (d.found("normalRange")) {
        auto const [lo, hi] = range(d, "normalRange");
        if (lo > 0.0 || hi < 0.0) {
            throw d.errorAt("normalRange", "'normalRange' must hold 0 (tensile forces are < 0, compressive > 0), found " +
                                               d.valueText("normalRange"));
        }
        s.normalMin = lo;
        s.normalMax = hi;
    }
    if (d.found("tangentialRange")) {
        auto const [lo, hi] = range(d, "tangentialRange");
        if (lo < 0.0) {
            throw d.errorAt("tangentialRange", "'tangentialRange' is of magnitudes: min must be >= 0, found " +
                                                   d.valueText("tangentialRange"));
        }
        s.tangentialMin = lo;
        s.tangentialMax = hi;
    }
    if (d.found("smallestForce")) s.smallestForce = d.scalar("smallestForce", Range::positive());
    d.warnUnknown(log);
    return s;
}

}  // namespace dem::post
