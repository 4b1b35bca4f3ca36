#pragma once
/// \file Range.hpp
/// The interval a number read from a dictionary must lie in: `kn` > 0, `inclination` in
/// [0, 90), `nGrains` >= 1. A value outside it is an InputError naming the interval
/// ("constant/granularProperties:3: 'kn' must be > 0, found -1e6").

#include <limits>
#include <string>

namespace dem::caseio {

struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minIncluded = true;  ///< closed lower end: min itself is allowed
    bool maxIncluded = true;  ///< closed upper end: max itself is allowed

    /// Everything (the default): no constraint.
    static Range any() { return {}; }
    /// (0, inf): stiffnesses, densities, time steps.
    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
    /// [0, inf): damping, friction, angles that may be zero.
    static Range nonNegative() { return atLeast(0.0); }
    /// [a, inf).
    static Range atLeast(double a) { return {a, std::numeric_limits<double>::infinity(), true, true}; }
    /// [a, b].
    static Range closed(double a, double b) { return {a, b, true, true}; }
    /// [a, b).
    static Range closedOpen(double a, double b) { return {a, b, true, false}; }
    /// (a, b).
    static Range open(double a, double b) { return {a, b, false, false}; }
    /// (a, b]
    static Range openClosed(double a, double b) { return {a, b, false, true}; }

    /// True if `value` lies inside the range.
    bool contains(double value) const;

    /// True if the range is the whole real line (nothing to check).
    bool isUnbounded() const;

    /// The constraint in words: "> 0", ">= 1", "<= 90", "in [0, 90)".
    std::string describe() const;
};

}  // namespace dem::caseio
