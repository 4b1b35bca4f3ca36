#pragma once
/// \file SteadyStateOutput.hpp
/// The steadyState application's settings and outputs (SteadyState.hpp, docs/physics.md 7.1).
///
/// `system/steadyStateDict` (optional; every key has a default):
///
///     window             50;    // window length in tau = sqrt(<d> / g) (> 0)
///     keTolerance        0.02;  // largest relative change of the mean KE between consecutive windows (> 0)
///     boundaryTolerance  1;     // largest spread of the plug boundary's window means, in <d> (>= 0)
///     boundaryWindows    3;     // how many windows that spread is taken over (>= 1)
///     restThreshold      1e-3;  // mean normalizedKE below which a window is at rest (0: no arrest check)
///     criterion          consecutive;  // or trend (SteadyState.hpp): a line through the window means
///     trendWindows       6;     // fewest windows in a trend fit (>= 3)
///     trendTolerance     0.1;   // largest relative KE drift over a fitted span (> 0)
///     trendSignificance  2;     // standard errors beyond which a drift is significant (> 0)
///
/// `postProcessing/steadyState/windows.dat`, one row per window, columns
///     window start end keSamples keMean keError keChange keSteady boundarySamples boundaryMean
///     boundarySpread boundaryStable keTrend keTrendError keTrendSteady boundaryTrend
///     boundaryTrendError boundaryTrendStable
/// (keMean: the mean normalizedKE of energy.dat's rows in the window; boundaryMean: the mean
/// boundaryHeightByD of layerProfile -timeSeries's boundary.dat; nan where a window has none).
///
/// `postProcessing/steadyState/report` (a dictionary): the settings, tau, windowLength [s],
/// windows; keSteadyWindow keSteadyTime boundarySteadyWindow boundarySteadyTime steadyWindow
/// steadyTime steady, arrested arrestedWindow arrestedTime (the flow stopped: every window from
/// there on at rest) (-1 and nan for what was not found); averageFrom (steadyTime, or the middle of
/// the run when it is not steady); steadyKE steadyKEError steadyBoundary
/// steadyBoundaryError (over the steady windows); averagedKETrend averagedKETrendError
/// averagedBoundaryTrend averagedBoundaryTrendError (the drift of the windows averaged, from
/// averageFrom on); noiseLimited; lastKEChange.

#include "dem/caseio/Dictionary.hpp"
#include "dem/post/SteadyState.hpp"

#include <iosfwd>
#include <string>
#include <vector>

namespace dem::post {

struct SteadyStateDict {
    double windowByTau = 50;
    SteadyStateSettings settings;  ///< windowLength still 0: it needs tau
};

/// Reads the dictionary with range checks (file:line) and warns about unknown keywords on `log`.
SteadyStateDict readSteadyStateDict(caseio::Dictionary const& dict, std::ostream& log);

std::vector<std::string> steadyWindowColumns();
std::vector<std::vector<double>> steadyWindowRows(SteadyState const& result);

caseio::Dictionary steadyStateReport(SteadyState const& result, SteadyStateDict const& dict, double tau);

}  // namespace dem::post
