#include "dem/post/SteadyStateOutput.hpp"

#include <cmath>
#include <ostream>

namespace dem::post {

using caseio::Range;

namespace {

void setNumber(caseio::Dictionary& d, std::string const& key, double value) {
    if (std::isfinite(value)) {
        d.set(key, value);
    } else {
        d.set(key, std::string("nan"));
    }
}

}  // namespace

SteadyStateDict readSteadyStateDict(caseio::Dictionary const& dict, std::ostream& log) {
    SteadyStateDict s;
    s.windowByTau = dict.scalarOr("window", s.windowByTau, Range::positive());
    s.settings.keTolerance = dict.scalarOr("keTolerance", s.settings.keTolerance, Range::positive());
    s.settings.boundaryTolerance =
        dict.scalarOr("boundaryTolerance", s.settings.boundaryTolerance, Range::nonNegative());
    s.settings.boundaryWindows =
        static_cast<int>(dict.integerOr("boundaryWindows", s.settings.boundaryWindows, Range::closed(1, 1000)));
    s.settings.restThreshold = dict.scalarOr("restThreshold", s.settings.restThreshold, Range::nonNegative());
    s.settings.criterion = dict.choiceOr("criterion", "consecutive", {"consecutive", "trend"}) == "trend"
                               ? SteadyCriterion::trend
                               : SteadyCriterion::consecutive;
    s.settings.trendWindows =
        static_cast<int>(dict.integerOr("trendWindows", s.settings.trendWindows, Range::closed(3, 100000)));
    s.settings.trendTolerance = dict.scalarOr("trendTolerance", s.settings.trendTolerance, Range::positive());
    s.settings.trendSignificance =
        dict.scalarOr("trendSignificance", s.settings.trendSignificance, Range::positive());
    dict.warnUnknown(log);
    return s;
}

std::vector<std::string> steadyWindowColumns() {
    return {"window",     "start",   "end",      "keSamples",       "keMean",       "keError",
            "keChange",   "keSteady", "boundarySamples", "boundaryMean", "boundarySpread", "boundaryStable",
            "keTrend",    "keTrendError", "keTrendSteady", "boundaryTrend", "boundaryTrendError",
            "boundaryTrendStable"};
}

std::vector<std::vector<double>> steadyWindowRows(SteadyState const& r) {
    std::vector<std::vector<double>> rows;
    for (std::size_t k = 0; k < r.windows.size(); ++k) {
        auto const& w = r.windows[k];
        rows.push_back({static_cast<double>(k), w.start, w.end, static_cast<double>(w.keSamples), w.keMean, w.keError,
                        w.keChange, w.keSteady ? 1.0 : 0.0, static_cast<double>(w.boundarySamples), w.boundaryMean,
                        w.boundarySpread, w.boundaryStable ? 1.0 : 0.0, w.keTrend, w.keTrendError,
                        w.keTrendSteady ? 1.0 : 0.0, w.boundaryTrend, w.boundaryTrendError,
                        w.boundaryTrendStable ? 1.0 : 0.0});
    }
    return rows;
}

caseio::Dictionary steadyStateReport(SteadyState const& r, SteadyStateDict const& dict, double tau) {
    caseio::Dictionary d("report");
    d.set("window", dict.windowByTau);
    d.set("keTolerance", dict.settings.keTolerance);
    d.set("boundaryTolerance", dict.settings.boundaryTolerance);
    d.set("boundaryWindows", dict.settings.boundaryWindows);
    d.set("restThreshold", dict.settings.restThreshold);
    d.set("criterion", std::string(dict.settings.criterion == SteadyCriterion::trend ? "trend" : "consecutive"));
    d.set("trendWindows", dict.settings.trendWindows);
    d.set("trendTolerance", dict.settings.trendTolerance);
    d.set("trendSignificance", dict.settings.trendSignificance);
    d.set("tau", tau);
    d.set("windowLength", dict.windowByTau * tau);
    d.set("windows", static_cast<std::int64_t>(r.windows.size()));
    d.set("hasBoundary", r.hasBoundary);
    d.set("keSteadyWindow", r.keWindow);
    setNumber(d, "keSteadyTime", r.startOf(r.keWindow));
    d.set("boundarySteadyWindow", r.boundaryWindow);
    setNumber(d, "boundarySteadyTime", r.startOf(r.boundaryWindow));
    d.set("steady", r.steady());
    d.set("arrested", r.arrested());
    d.set("arrestedWindow", r.arrestedWindow);
    setNumber(d, "arrestedTime", r.startOf(r.arrestedWindow));
    d.set("neverFlowed", r.neverFlowed);
    d.set("steadyWindow", r.steadyWindow);
    setNumber(d, "steadyTime", r.startOf(r.steadyWindow));
    d.set("averageFrom", r.averageFrom);
    setNumber(d, "steadyKE", r.steadyKE);
    setNumber(d, "steadyKEError", r.steadyKEError);
    setNumber(d, "steadyBoundary", r.steadyBoundary);
    setNumber(d, "steadyBoundaryError", r.steadyBoundaryError);
    setNumber(d, "averagedKETrend", r.averagedKETrend);
    setNumber(d, "averagedKETrendError", r.averagedKETrendError);
    setNumber(d, "averagedBoundaryTrend", r.averagedBoundaryTrend);
    setNumber(d, "averagedBoundaryTrendError", r.averagedBoundaryTrendError);
    d.set("noiseLimited", r.noiseLimited);
    setNumber(d, "lastKEChange", r.windows.empty() ? std::nan("") : r.windows.back().keChange);
    return d;
}

}  // namespace dem::post
