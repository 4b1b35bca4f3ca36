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

}  // namespace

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
    if (s.restThreshold > 0) {
        double const rest = s.restThreshold;
        int const atRest = firstFromWhichAllPass(out.windows, [rest](SteadyWindow const& x) { return x.keMean < rest; });
        // At rest from the first window on: it never flowed (too short a run, or an angle below
        // the one at which the sample starts), which is not a flow that stopped.
        out.neverFlowed = atRest == 0;
        out.arrestedWindow = atRest > 0 ? atRest : -1;
    }
    out.keWindow = firstFromWhichAllPass(out.windows, [](SteadyWindow const& x) { return x.keSteady; });
    if (out.hasBoundary) {
        out.boundaryWindow = firstFromWhichAllPass(out.windows, [](SteadyWindow const& x) { return x.boundaryStable; });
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
    if (out.windows.size() >= 2) {
        auto const& a = out.windows[out.windows.size() - 2];
        auto const& b = out.windows.back();
        double const changeError = std::hypot(a.keError, b.keError) / std::abs(a.keMean);
        out.noiseLimited = !(changeError <= s.keTolerance / 2);  // NaN (one sample per window) counts as limited
    }
    return out;
}

}  // namespace dem::post
