#include "dem/post/SteadyState.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dem::post {

namespace {

void checkSeries(std::vector<double> const& time, std::vector<double> const& value, char const* what) {
    if (time.size() != value.size()) throw std::invalid_argument(std::string(what) + ": as many times as values needed");
    for (std::size_t k = 1; k < time.size(); ++k) {
        if (time[k] < time[k - 1]) throw std::invalid_argument(std::string(what) + ": the times decrease");
    }
}

struct Sums {
    int n = 0;
    double sum = 0, squares = 0;
    void add(double x) {
        if (!std::isfinite(x)) return;
        ++n;
        sum += x;
        squares += x * x;
    }
    double mean() const { return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN(); }
    double error() const {
        if (n < 2) return std::numeric_limits<double>::quiet_NaN();
        double const m = mean();
        return std::sqrt(std::max(0.0, (squares - n * m * m) / (n - 1)) / n);
    }
};

/// The window of time t (windows [t0 + kW, t0 + (k+1)W)), or -1 beyond the last full one.
int windowOf(double t, double t0, double w, int count) {
    auto const k = static_cast<int>(std::floor((t - t0) / w));
    return k >= 0 && k < count ? k : -1;
}

/// The first window from which `pass` holds to the end; -1 if the last fails.
template <class Pass>
int firstFromWhichAllPass(std::vector<SteadyWindow> const& windows, Pass pass) {
    int first = -1;
    for (int k = static_cast<int>(windows.size()) - 1; k >= 0 && pass(windows[static_cast<std::size_t>(k)]); --k) {
        first = k;
    }
    return first;
}

/// The drift of the finite `field` means of windows [first, windows.size()) against the windows'
/// centres; NaN where fewer than three are finite.
template <class Field>
LineDrift windowDrift(std::vector<SteadyWindow> const& windows, std::size_t first, Field field) {
    std::vector<double> x, y;
    for (std::size_t k = first; k < windows.size(); ++k) {
        double const v = field(windows[k]);
        if (!std::isfinite(v)) continue;
        x.push_back(0.5 * (windows[k].start + windows[k].end));
        y.push_back(v);
    }
    return lineDrift(x, y);
}

double keOf(SteadyWindow const& w) { return w.keMean; }
double boundaryOf(SteadyWindow const& w) { return w.boundaryMean; }

/// Relative to the mean (the kinetic energy's drift).
LineDrift relative(LineDrift d) {
    double const scale = std::abs(d.mean);
    d.change /= scale;
    d.changeError /= scale;
    return d;
}

/// The trend rule (SteadyState.hpp): the earliest of the first `fits` windows whose own fit
/// passes, with no significant fit after it; -1 if none.
template <class Passes, class Significant>
int firstTrendWindow(std::vector<SteadyWindow> const& windows, int fits, Passes passes, Significant significant) {
    int first = -1;
    for (int k = fits - 1; k >= 0; --k) {
        auto const& w = windows[static_cast<std::size_t>(k)];
        if (passes(w)) first = k;
        if (significant(w)) break;
    }
    return first;
}

}  // namespace

LineDrift lineDrift(std::vector<double> const& x, std::vector<double> const& y) {
    LineDrift out;
    std::size_t const n = std::min(x.size(), y.size());
    if (n < 3) return out;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    out.mean = my;
    if (!(sxx > 0)) return out;
    double const slope = sxy / sxx;
    double residuals = 0;
    for (std::size_t i = 0; i < n; ++i) {
        double const r = y[i] - my - slope * (x[i] - mx);
        residuals += r * r;
    }
    double const span = x[n - 1] - x[0];
    out.change = slope * span;
    out.changeError = std::sqrt(residuals / static_cast<double>(n - 2) / sxx) * std::abs(span);
    return out;
}

double SteadyState::startOf(int window) const {
    return window >= 0 && window < static_cast<int>(windows.size()) ? windows[static_cast<std::size_t>(window)].start
                                                                   : std::numeric_limits<double>::quiet_NaN();
}

SteadyState detectSteadyState(std::vector<double> const& keTime, std::vector<double> const& ke,
                              std::vector<double> const& boundaryTime, std::vector<double> const& boundary,
                              SteadyStateSettings const& s) {
    checkSeries(keTime, ke, "kinetic energy");
    checkSeries(boundaryTime, boundary, "boundary");
    if (keTime.empty()) throw std::invalid_argument("no kinetic energy to look at");
    if (!(s.windowLength > 0)) throw std::invalid_argument("the window length must be > 0");
    if (!(s.keTolerance > 0)) throw std::invalid_argument("the kinetic energy tolerance must be > 0");
    if (!(s.boundaryTolerance >= 0)) throw std::invalid_argument("the boundary tolerance must be >= 0");
    if (s.boundaryWindows < 1) throw std::invalid_argument("the boundary needs one window or more");
    if (!(s.restThreshold >= 0)) throw std::invalid_argument("the rest threshold must be >= 0");
    if (s.trendWindows < 3) throw std::invalid_argument("a trend needs three windows or more");
    if (!(s.trendTolerance > 0)) throw std::invalid_argument("the trend tolerance must be > 0");
    if (!(s.trendSignificance > 0)) throw std::invalid_argument("the trend significance must be > 0");

    double const t0 = keTime.front(), w = s.windowLength;
    // Full windows only; a slack of 1e-9 W lets a run that ends on a window's end keep it.
    auto const count = static_cast<int>(std::floor((keTime.back() - t0) / w + 1e-9));
    SteadyState out;
    out.hasBoundary = !boundary.empty();
    out.windows.resize(static_cast<std::size_t>(std::max(count, 0)));
    std::vector<Sums> keSums(out.windows.size()), boundarySums(out.windows.size());
    for (std::size_t i = 0; i < keTime.size(); ++i) {
        if (int const k = windowOf(keTime[i], t0, w, count); k >= 0) keSums[static_cast<std::size_t>(k)].add(ke[i]);
    }
    for (std::size_t i = 0; i < boundaryTime.size(); ++i) {
        if (int const k = windowOf(boundaryTime[i], t0, w, count); k >= 0) {
            boundarySums[static_cast<std::size_t>(k)].add(boundary[i]);
        }
    }
    for (std::size_t k = 0; k < out.windows.size(); ++k) {
        auto& win = out.windows[k];
        win.start = t0 + static_cast<double>(k) * w;
        win.end = win.start + w;
        win.keSamples = keSums[k].n;
        win.keMean = keSums[k].mean();
        win.keError = keSums[k].error();
        if (k >= 1) {
            double const previous = out.windows[k - 1].keMean;
            win.keChange = (win.keMean - previous) / std::abs(previous);
            win.keSteady = std::abs(win.keChange) < s.keTolerance;  // false for NaN
        }
        win.boundarySamples = boundarySums[k].n;
        win.boundaryMean = boundarySums[k].mean();
        if (k + 1 >= static_cast<std::size_t>(s.boundaryWindows)) {
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            bool all = true;
            for (std::size_t j = k + 1 - static_cast<std::size_t>(s.boundaryWindows); j <= k; ++j) {
                double const m = out.windows[j].boundaryMean;
                all = all && std::isfinite(m);
                lo = std::min(lo, m);
                hi = std::max(hi, m);
            }
            if (all) {
                win.boundarySpread = hi - lo;
                win.boundaryStable = win.boundarySpread <= s.boundaryTolerance;
            }
        }
    }
    // Every window's trend to the end, where trendWindows windows or more remain.
    int const fits = std::max(0, static_cast<int>(out.windows.size()) - s.trendWindows + 1);
    for (std::size_t k = 0; k < static_cast<std::size_t>(fits); ++k) {
        auto& win = out.windows[k];
        LineDrift const drift = relative(windowDrift(out.windows, k, keOf));
        win.keTrend = drift.change;
        win.keTrendError = drift.changeError;
        win.keTrendSteady = std::abs(drift.change) < s.trendTolerance &&
                            std::abs(drift.change) <= s.trendSignificance * drift.changeError;
        if (out.hasBoundary) {
            LineDrift const b = windowDrift(out.windows, k, boundaryOf);
            win.boundaryTrend = b.change;
            win.boundaryTrendError = b.changeError;
            win.boundaryTrendStable = std::abs(b.change) <= s.boundaryTolerance &&
                                      std::abs(b.change) <= s.trendSignificance * b.changeError;
        }
    }
    if (s.restThreshold > 0) {
        double const rest = s.restThreshold;
        int const atRest = firstFromWhichAllPass(out.windows, [rest](SteadyWindow const& x) { return x.keMean < rest; });
        // At rest from the first window on: it never flowed (too short a run, or an angle below
        // the one at which the sample starts), which is not a flow that stopped.
        out.neverFlowed = atRest == 0;
        out.arrestedWindow = atRest > 0 ? atRest : -1;
    }
    bool const trend = s.criterion == SteadyCriterion::trend;
    double const z = s.trendSignificance;
    out.keWindow = trend ? firstTrendWindow(
                               out.windows, fits, [](SteadyWindow const& x) { return x.keTrendSteady; },
                               [z](SteadyWindow const& x) { return std::abs(x.keTrend) > z * x.keTrendError; })
                         : firstFromWhichAllPass(out.windows, [](SteadyWindow const& x) { return x.keSteady; });
    if (out.hasBoundary) {
        out.boundaryWindow =
            trend ? firstTrendWindow(
                        out.windows, fits, [](SteadyWindow const& x) { return x.boundaryTrendStable; },
                        [z](SteadyWindow const& x) { return std::abs(x.boundaryTrend) > z * x.boundaryTrendError; })
                  : firstFromWhichAllPass(out.windows, [](SteadyWindow const& x) { return x.boundaryStable; });
        if (out.keWindow >= 0 && out.boundaryWindow >= 0) out.steadyWindow = std::max(out.keWindow, out.boundaryWindow);
    } else {
        out.steadyWindow = out.keWindow;
    }
    if (out.steady()) {
        Sums keBlocks, boundaryBlocks;
        for (auto k = static_cast<std::size_t>(out.steadyWindow); k < out.windows.size(); ++k) {
            keBlocks.add(out.windows[k].keMean);
            boundaryBlocks.add(out.windows[k].boundaryMean);
        }
        out.steadyKE = keBlocks.mean();
        out.steadyKEError = keBlocks.error();
        out.steadyBoundary = boundaryBlocks.mean();
        out.steadyBoundaryError = boundaryBlocks.error();
    }
    out.averageFrom = out.steady() ? out.startOf(out.steadyWindow) : t0 + 0.5 * (keTime.back() - t0);
    std::size_t averaged = 0;
    while (averaged < out.windows.size() && out.windows[averaged].start < out.averageFrom - 1e-9 * w) ++averaged;
    LineDrift const keDrift = relative(windowDrift(out.windows, averaged, keOf));
    out.averagedKETrend = keDrift.change;
    out.averagedKETrendError = keDrift.changeError;
    if (out.hasBoundary) {
        LineDrift const b = windowDrift(out.windows, averaged, boundaryOf);
        out.averagedBoundaryTrend = b.change;
        out.averagedBoundaryTrendError = b.changeError;
    }
    if (trend) {
        // A significant drift is a drift, whatever the noise; an insignificant one that the noise
        // would let reach the tolerance cannot be told from a steady state.
        bool const significant = std::abs(out.averagedKETrend) > s.trendSignificance * out.averagedKETrendError;
        out.noiseLimited = !significant && !(s.trendSignificance * out.averagedKETrendError < s.trendTolerance);
    } else if (out.windows.size() >= 2) {
        auto const& a = out.windows[out.windows.size() - 2];
        auto const& b = out.windows.back();
        double const changeError = std::hypot(a.keError, b.keError) / std::abs(a.keMean);
        out.noiseLimited = !(changeError <= s.keTolerance / 2);  // NaN (one sample per window) counts as limited
    }
    return out;
}

}  // namespace dem::post
