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

/// The drift of the finite `field` means of windows [first, last) against the windows'
/// centres; NaN where fewer than three are finite.
template <class Field>
LineDrift windowDrift(std::vector<SteadyWindow> const& windows, std::size_t first, std::size_t last, Field field) {
    std::vector<double> x, y;
    for (std::size_t k = first; k < last; ++k) {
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

struct TrendTest {
    LineDrift whole;      ///< the line from `first` to the end
    bool passes = false;  ///< the trend rule of SteadyState.hpp
};

/// The trend rule on windows [first, end): the line through them drifts by less than
/// `tolerance` (or as much, with orEqual) and not significantly, and neither does the line
/// through either half (first floor(n / 2) windows, the rest) significantly.
template <class Field>
TrendTest trendTest(std::vector<SteadyWindow> const& windows, std::size_t first, Field field, bool relativeChange,
                    double tolerance, bool orEqual, double significance) {
    auto const drift = [&](std::size_t a, std::size_t b) {
        LineDrift const d = windowDrift(windows, a, b, field);
        return relativeChange ? relative(d) : d;
    };
    auto const significant = [significance](LineDrift const& d) {
        return std::abs(d.change) > significance * d.changeError;  // false for NaN
    };
    std::size_t const end = windows.size(), middle = first + (end - first) / 2;
    TrendTest t;
    t.whole = drift(first, end);
    double const size = std::abs(t.whole.change);
    bool const small = orEqual ? size <= tolerance : size < tolerance;
    t.passes = small && std::isfinite(t.whole.changeError) && !significant(t.whole) && !significant(drift(first, middle)) &&
               !significant(drift(middle, end));
    return t;
}

/// The first of the first `fits` windows that `passes`; -1 if none.
template <class Passes>
int firstPassing(std::vector<SteadyWindow> const& windows, int fits, Passes passes) {
    for (int k = 0; k < fits; ++k) {
        if (passes(windows[static_cast<std::size_t>(k)])) return k;
    }
    return -1;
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
    double const windows = std::floor((keTime.back() - t0) / w + 1e-9);
    if (!(windows < 1e7)) throw std::invalid_argument("the window cuts the run into more than 1e7 windows");
    auto const count = static_cast<int>(windows);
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
        TrendTest const energy =
            trendTest(out.windows, k, keOf, true, s.trendTolerance, false, s.trendSignificance);
        win.keTrend = energy.whole.change;
        win.keTrendError = energy.whole.changeError;
        win.keTrendSteady = energy.passes;
        if (out.hasBoundary) {
            TrendTest const b =
                trendTest(out.windows, k, boundaryOf, false, s.boundaryTolerance, true, s.trendSignificance);
            win.boundaryTrend = b.whole.change;
            win.boundaryTrendError = b.whole.changeError;
            win.boundaryTrendStable = b.passes;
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
    out.keWindow = trend ? firstPassing(out.windows, fits, [](SteadyWindow const& x) { return x.keTrendSteady; })
                         : firstFromWhichAllPass(out.windows, [](SteadyWindow const& x) { return x.keSteady; });
    if (out.hasBoundary) {
        out.boundaryWindow =
            trend ? firstPassing(out.windows, fits, [](SteadyWindow const& x) { return x.boundaryTrendStable; })
                  : firstFromWhichAllPass(out.windows, [](SteadyWindow const& x) { return x.boundaryStable; });
        if (trend) {
            // Each window's test runs to the end, so the steady state starts where both pass at once.
            out.steadyWindow = firstPassing(out.windows, fits, [](SteadyWindow const& x) {
                return x.keTrendSteady && x.boundaryTrendStable;
            });
        } else if (out.keWindow >= 0 && out.boundaryWindow >= 0) {
            out.steadyWindow = std::max(out.keWindow, out.boundaryWindow);
        }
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
    LineDrift const keDrift = relative(windowDrift(out.windows, averaged, out.windows.size(), keOf));
    out.averagedKETrend = keDrift.change;
    out.averagedKETrendError = keDrift.changeError;
    if (out.hasBoundary) {
        LineDrift const b = windowDrift(out.windows, averaged, out.windows.size(), boundaryOf);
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
