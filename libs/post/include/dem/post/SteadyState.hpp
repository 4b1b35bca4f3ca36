#pragma once
/// \file SteadyState.hpp
/// When a flow has stopped drifting (docs/physics.md 7.1): the run is cut into consecutive windows of
/// equal length from its first time on (a last, partial window is left out). The state is steady
/// once
/// - the mean kinetic energy of each window differs from that of the window before by less than
///   `keTolerance` (2 %) of it, and
/// - the mean height of the plug boundary (the solid-like / fluid-like line) of the last
///   `boundaryWindows` (3) windows spreads (max - min) by no more than `boundaryTolerance`,
/// from a window on to the end of the run. Requiring every later window to pass, not only one
/// pair, keeps a flow at rest before it starts (the paper's Fig. 3a begins with a flat stretch)
/// from counting as steady. Each criterion is met "at window k" when its check that closes with
/// window k passes and every later one does too; the steady state begins at the start of the
/// later of the two windows (`steadyTime`), and averages should be taken from there on.
///
/// Noise: window means carry a standard error s / sqrt(n) over their samples (an underestimate
/// for correlated samples). When the standard error of the relative change between the last two
/// windows exceeds keTolerance / 2, the windows are too short to resolve the tolerance:
/// `noiseLimited` says so.
///
/// Trend (`criterion trend`, for small samples whose window means scatter by more than 2 %): a
/// straight line is fitted (least squares) through the window means from window k to the end, at
/// the windows' centres; its change from the first to the last centre is the drift over that span,
/// relative to the mean for the kinetic energy and in <d> for the boundary, and its standard error
/// comes from the residuals (the window means taken as independent: windows far longer than the
/// rows' correlation time; when they are not, the error is underestimated and fewer flows pass). A
/// drift is significant when it exceeds `trendSignificance` (2) standard errors. The kinetic
/// energy passes from window k when the line from k (at least `trendWindows` (6) windows) drifts
/// by less than `trendTolerance` (10 %) and not significantly, and the lines through each half of
/// that span (its first floor(n/2) windows, the rest) do not drift significantly either: a flow
/// that rises and falls again inside the span fails on one half. It has stopped drifting from the
/// first window that passes; the boundary likewise, with `boundaryTolerance` in <d> over the span.
/// Each test runs to the end of the run, so the flow is steady from the first window at which both
/// pass. Three tests per window, not one per later window: with a test for every later start, one
/// of the noisiest short spans would cross two standard errors by chance in most stationary runs.
/// Every window's line is reported either way, and so is the line over the windows averaged (from
/// averageFrom), the drift of what was averaged. `noiseLimited` is then set when that drift is not
/// significant but trendSignificance standard errors of it reach trendTolerance (the data cannot
/// tell a drift of the tolerance from none).
///
/// Arrest: a flow that stops is not "steady" by the 2 % rule (its kinetic energy keeps falling by
/// orders of magnitude). It is `arrested` from the first window on which every window to the end
/// has a mean normalised kinetic energy below `restThreshold` (default 1e-3: baseGlue calls a
/// sample settled at 1e-4; a flowing chute holds 0.1 and more), after a window that was not;
/// a run at rest from its first window on `neverFlowed`.

#include <limits>
#include <vector>

namespace dem::post {

enum class SteadyCriterion { consecutive, trend };

struct SteadyStateSettings {
    double windowLength = 0;         ///< [s], > 0
    SteadyCriterion criterion = SteadyCriterion::consecutive;
    int trendWindows = 6;            ///< fewest windows in a trend fit, >= 3
    double trendTolerance = 0.1;     ///< largest relative KE drift over a fitted span, > 0
    double trendSignificance = 2;    ///< standard errors beyond which a drift is significant, > 0
    double keTolerance = 0.02;       ///< relative change of the window means, > 0
    double boundaryTolerance = 1.0;  ///< spread of the boundary's window means (units of the boundary series)
    int boundaryWindows = 3;         ///< >= 1
    double restThreshold = 1e-3;     ///< mean KE below which a window is at rest (0: no arrest check)
};

struct SteadyWindow {
    double start = 0, end = 0;
    int keSamples = 0;
    double keMean = std::numeric_limits<double>::quiet_NaN();
    double keError = std::numeric_limits<double>::quiet_NaN();
    double keChange = std::numeric_limits<double>::quiet_NaN();  ///< (mean - previous mean) / previous mean
    bool keSteady = false;          ///< |keChange| < keTolerance
    int boundarySamples = 0;
    double boundaryMean = std::numeric_limits<double>::quiet_NaN();
    double boundarySpread = std::numeric_limits<double>::quiet_NaN();  ///< over this and the windows before
    bool boundaryStable = false;    ///< boundarySpread <= boundaryTolerance
    /// The straight line through the window means from this window to the end: its change over
    /// the span (relative to the mean for the KE, in boundary units for the boundary) and that
    /// change's standard error. NaN in the last trendWindows - 1 windows (too few to follow) and
    /// where fewer than three of the means are finite.
    double keTrend = std::numeric_limits<double>::quiet_NaN();
    double keTrendError = std::numeric_limits<double>::quiet_NaN();
    bool keTrendSteady = false;      ///< the trend rule passes from this window (|keTrend| < trendTolerance, ...)
    double boundaryTrend = std::numeric_limits<double>::quiet_NaN();
    double boundaryTrendError = std::numeric_limits<double>::quiet_NaN();
    bool boundaryTrendStable = false;  ///< likewise the boundary (|boundaryTrend| <= boundaryTolerance, ...)
};

/// A straight line through (x, y) by least squares: its change from the first to the last x,
/// `change`, and that change's standard error from the residuals (n - 2 degrees of freedom). NaN
/// for fewer than three points or a single x.
struct LineDrift {
    double change = std::numeric_limits<double>::quiet_NaN();
    double changeError = std::numeric_limits<double>::quiet_NaN();
    double mean = std::numeric_limits<double>::quiet_NaN();  ///< of the y
};
LineDrift lineDrift(std::vector<double> const& x, std::vector<double> const& y);

struct SteadyState {
    std::vector<SteadyWindow> windows;
    int keWindow = -1;        ///< the window from which the kinetic energy stopped drifting; -1: not yet
    int boundaryWindow = -1;  ///< likewise the boundary; -1: not yet (or no boundary series)
    int steadyWindow = -1;    ///< consecutive: max of the two when both are found; trend: the first window where both pass
    int arrestedWindow = -1;  ///< the window from which every window is at rest, after one that was not; -1: not arrested
    bool neverFlowed = false; ///< every window at rest (the flow never started)
    bool noiseLimited = false;
    bool hasBoundary = false;  ///< a boundary series was given
    /// Over the windows from steadyWindow to the end (NaN when not steady): the mean of the window
    /// means, and its standard error from their scatter (block averaging: the windows are far
    /// longer than the samples' correlation time, so this error holds for correlated samples;
    /// NaN for one window).
    double steadyKE = std::numeric_limits<double>::quiet_NaN();
    double steadyKEError = std::numeric_limits<double>::quiet_NaN();
    double steadyBoundary = std::numeric_limits<double>::quiet_NaN();
    double steadyBoundaryError = std::numeric_limits<double>::quiet_NaN();
    /// Where averages should start: the start of the steady state; when there is none, the middle
    /// of the run (a fallback the scripts use so that a short run is still analysed, and say so).
    double averageFrom = 0;
    /// The trend over the windows averaged (those starting at averageFrom or later; NaN with
    /// fewer than three): the drift of what was averaged, whichever criterion decided.
    double averagedKETrend = std::numeric_limits<double>::quiet_NaN();
    double averagedKETrendError = std::numeric_limits<double>::quiet_NaN();
    double averagedBoundaryTrend = std::numeric_limits<double>::quiet_NaN();
    double averagedBoundaryTrendError = std::numeric_limits<double>::quiet_NaN();

    bool steady() const { return steadyWindow >= 0; }
    bool arrested() const { return arrestedWindow >= 0; }
    /// The start of a window, or NaN for -1.
    double startOf(int window) const;
};

/// Cuts (keTime, ke) and (boundaryTime, boundary) into windows of settings.windowLength from
/// keTime.front() on and applies the criteria above. An empty boundary series checks the
/// kinetic energy alone (steadyWindow = keWindow, hasBoundary false). std::invalid_argument if
/// the series are empty or unequal in length, times decrease, or a setting is out of range.
SteadyState detectSteadyState(std::vector<double> const& keTime, std::vector<double> const& ke,
                              std::vector<double> const& boundaryTime, std::vector<double> const& boundary,
                              SteadyStateSettings const& settings);

}  // namespace dem::post
