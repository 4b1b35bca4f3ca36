// steadyState's work (SteadyStateRun.hpp); the computing is in libs/post (SteadyState.hpp).

#include "dem/tools/SteadyStateRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/NumberFormat.hpp"
#include "dem/caseio/Table.hpp"
#include "dem/post/Gnuplot.hpp"
#include "dem/post/PlainTable.hpp"
#include "dem/post/SampleMeans.hpp"
#include "dem/post/SteadyStateOutput.hpp"
#include "dem/vtkio/ParticleFile.hpp"
#include <cmath>
#include <sstream>
#include <filesystem>
#include <string>
#include <vector>
#include <ostream>

namespace dem::tools {

namespace {

using caseio::formatNumber;

namespace fs = std::filesystem;
using dem::caseio::CaseDirectory;
using dem::caseio::InputError;
namespace post = dem::post;

constexpr char const* application = "steadyState";


struct Series {
    std::vector<double> time, value;
};

Series column(post::PlainTable const& table, std::string const& name) {
    std::size_t const t = table.column("time"), v = table.column(name);
    Series s;
    for (auto const& row : table.rows) {
        s.time.push_back(row[t]);
        s.value.push_back(row[v]);
    }
    return s;
}

/// <d> of the latest time folder's mobile grains, for tau = sqrt(<d> / g).
double meanDiameter(CaseDirectory const& run) {
    auto const latest = run.latestTime();
    if (!latest) throw InputError("no time folder, so no <d> for the window length in tau = sqrt(<d> / g)");
    auto const frame = dem::vtkio::readParticles(latest->path / "particles.vtp");
    auto const means = post::sampleMeans(frame.particles);
    if (means.mobileGrains == 0) throw InputError(latest->name + "/particles.vtp: no mobile grain, so no <d>");
    return means.meanDiameter;
}

std::string percent(double change, double error) {
    return formatNumber(100 * change) + " +- " + formatNumber(100 * error) + " %";
}

void report(post::SteadyState const& r, double tau, post::SteadyStateDict const& dict, std::ostream& log) {
    bool const trend = dict.settings.criterion == post::SteadyCriterion::trend;
    log << application << ": " << r.windows.size() << " windows of " << formatNumber(dict.windowByTau) << " tau ("
        << formatNumber(dict.windowByTau * tau) << " s, tau = " << formatNumber(tau) << " s)";
    if (!r.windows.empty()) log << " from t = " << formatNumber(r.windows.front().start);
    if (trend) {
        log << "; criterion trend: a line through " << dict.settings.trendWindows << " window means or more drifts by less than "
            << formatNumber(100 * dict.settings.trendTolerance) << " % and within " << formatNumber(dict.settings.trendSignificance)
            << " standard errors";
    } else {
        log << "; criterion consecutive: window means within " << formatNumber(100 * dict.settings.keTolerance)
            << " % of the one before";
    }
    log << "\n";
    auto const when = [&](int k) {
        return k >= 0 ? "window " + std::to_string(k) + " (t = " + formatNumber(r.startOf(k)) + " s)" : std::string("not yet");
    };
    log << application << ": kinetic energy stopped drifting: " << when(r.keWindow) << "\n";
    if (r.hasBoundary) {
        log << application << ": plug boundary stopped drifting: " << when(r.boundaryWindow) << "\n";
    } else {
        log << application << ": no postProcessing/layerProfile/timeSeries/boundary.dat (run layerProfile "
            << "-timeSeries): the kinetic energy alone decides\n";
    }
    if (r.steady()) {
        log << application << ": steady from t = " << formatNumber(r.startOf(r.steadyWindow)) << " s (" << r.windows.size() - r.steadyWindow
            << " windows): normalizedKE " << formatNumber(r.steadyKE) << " +- " << formatNumber(r.steadyKEError);
        if (r.hasBoundary) log << ", boundary " << formatNumber(r.steadyBoundary) << " +- " << formatNumber(r.steadyBoundaryError) << " <d>";
        log << "; average with -time '" << formatNumber(r.startOf(r.steadyWindow)) << ":'\n";
    } else {
        log << application << ": not steady";
        if (trend && r.windows.size() < static_cast<std::size_t>(dict.settings.trendWindows)) {
            log << " (fewer than trendWindows windows: run longer or use shorter windows)";
        } else if (!trend && !r.windows.empty() && std::isfinite(r.windows.back().keChange)) {
            log << " (last change of the mean kinetic energy " << formatNumber(100 * r.windows.back().keChange) << " %)";
        } else if (r.windows.size() < 2) {
            log << " (fewer than two windows: run longer or use a shorter window)";
        }
        log << "; averageFrom in the report: t = " << formatNumber(r.averageFrom) << " s, the middle of the run (a fallback)\n";
    }
    if (std::isfinite(r.averagedKETrend)) {
        log << application << ": over the windows from t = " << formatNumber(r.averageFrom)
            << " s a line through the window means drifts: normalizedKE " << percent(r.averagedKETrend, r.averagedKETrendError);
        if (std::isfinite(r.averagedBoundaryTrend)) {
            log << ", boundary " << formatNumber(r.averagedBoundaryTrend) << " +- " << formatNumber(r.averagedBoundaryTrendError) << " <d>";
        }
        log << "\n";
    }
    if (r.arrested()) {
        log << application << ": the flow stopped: every window from t = " << formatNumber(r.startOf(r.arrestedWindow))
            << " s on has a mean normalizedKE below restThreshold (arrested)\n";
    } else if (r.neverFlowed) {
        log << application << ": every window has a mean normalizedKE below restThreshold: the flow never started\n";
    }
    if (r.noiseLimited && trend) {
        log << application << ": warning: the window means are too noisy to resolve trendTolerance (" << formatNumber(dict.settings.trendSignificance)
            << " standard errors of the averaged drift reach it, and the drift is not significant): a longer run, or a larger trendTolerance\n";
    } else if (r.noiseLimited) {
        log << application << ": warning: the window means are too noisy to resolve the tolerance (the standard "
            << "error of their change exceeds half of it): longer windows, more rows in energy.dat, or criterion trend\n";
    }
}

}  // namespace

int runSteadyState(caseio::CaseDirectory const& run, SteadyStateOptions const& options, std::ostream& log) {

    post::SteadyStateDict dict;
    if (run.hasSystemDict("steadyStateDict")) dict = post::readSteadyStateDict(run.systemDict("steadyStateDict"), log);
    double const g = dem::app::readGravity(run, log).magnitude;
    if (!(g > 0)) throw InputError("constant/gravity: 'g' must be > 0 for steadyState (tau = sqrt(<d> / g))");
    fs::path const energyFile = run.root() / "postProcessing" / "energy" / "energy.dat";
    if (!fs::exists(energyFile)) throw InputError("postProcessing/energy/energy.dat: missing (run wetFlowSolver first)");
    auto const energy = post::readPlainTable(energyFile, "postProcessing/energy/energy.dat");
    energy.requireFinite("time");
    energy.requireFinite("normalizedKE");
    energy.requireNonDecreasing("time");
    auto const ke = column(energy, "normalizedKE");
    if (ke.time.empty()) throw InputError("postProcessing/energy/energy.dat: no rows");
    fs::path const boundaryFile = run.root() / "postProcessing" / "layerProfile" / "timeSeries" / "boundary.dat";
    Series boundary;
    if (fs::exists(boundaryFile)) {
        auto const table = post::readPlainTable(boundaryFile, "postProcessing/layerProfile/timeSeries/boundary.dat");
        table.requireFinite("time");
        table.requireNonDecreasing("time");
        boundary = column(table, "boundaryHeightByD");
    }
    double const tau = std::sqrt(meanDiameter(run) / g);
    auto settings = dict.settings;
    settings.windowLength = dict.windowByTau * tau;
    if (double const windows = (ke.time.back() - ke.time.front()) / settings.windowLength; windows > 1e6) {
        std::ostringstream m;
        m << "system/steadyStateDict: window " << dict.windowByTau << " tau (" << settings.windowLength << " s) cuts the run's "
          << ke.time.back() - ke.time.front() << " s into " << windows << " windows (at most 1e6); use a longer window";
        throw InputError(m.str());
    }
    post::SteadyState result;
    try {
        result = post::detectSteadyState(ke.time, ke.value, boundary.time, boundary.value, settings);
    } catch (std::invalid_argument const& e) {
        throw InputError(std::string("cannot look for the steady state: ") + e.what());
    }

    fs::path const folder = run.postProcessingDir(application, "");
    dem::caseio::writeTable(folder / "windows.dat", post::steadyWindowColumns(), post::steadyWindowRows(result));
    post::steadyStateReport(result, dict, tau).write(folder / "report", "report", "postProcessing/steadyState");
    report(result, tau, dict, log);
    log << application << ": -> " << (folder / "report").string() << ", " << (folder / "windows.dat").string() << "\n";
    if (options.plot) {
        post::runPlotScript(application, "steadyState.gp",
                            {energyFile.string(), (folder / "windows.dat").string(),
                             fs::exists(boundaryFile) ? boundaryFile.string() : "", folder.string(),
                             result.steady() ? formatNumber(result.startOf(result.steadyWindow)) : "",
                             std::isfinite(result.averagedKETrend) ? formatNumber(result.averageFrom, "%.17g") : ""},
                            log);
    }
    return 0;
}


}  // namespace dem::tools
