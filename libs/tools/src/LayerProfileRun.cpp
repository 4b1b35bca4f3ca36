// layerProfile's work (LayerProfileRun.hpp); the computing is in libs/post (FrameProfile.hpp and
// what it includes).

#include "dem/tools/LayerProfileRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/NumberFormat.hpp"
#include "dem/caseio/Table.hpp"
#include "dem/post/BagnoldOutput.hpp"
#include "dem/post/FrameProfile.hpp"
#include "dem/post/Gnuplot.hpp"
#include "dem/post/PlainTable.hpp"
#include "dem/post/ProfileAverage.hpp"
#include "dem/post/ProfileOutput.hpp"
#include "dem/post/TimeSeries.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"
#include <filesystem>
#include <optional>
#include <string>
#include <vector>
#include <ostream>

namespace dem::tools {

namespace {

using caseio::formatNumber;

namespace fs = std::filesystem;
using dem::caseio::CaseDirectory;
using dem::caseio::InputError;
using dem::caseio::TimeFolder;
namespace post = dem::post;

constexpr char const* application = "layerProfile";

/// What the case says, read and checked before any time folder is.
struct CaseInput {
    post::LayerProfileSettings settings;
    dem::app::AnalysisCase grains;  ///< domain, g and density
};

CaseInput readCase(CaseDirectory const& run, std::ostream& log) {
    CaseInput in;
    in.settings = post::readLayerProfileSettings(run.systemDict("layerProfileDict"), log);
    in.grains = dem::app::readAnalysisCase(run, application, "velocities are normalised by sqrt(g <d>)", log);
    return in;
}

/// Reads and analyses one time folder; a frame that cannot be analysed is an InputError naming it.
post::FrameProfile analyse(TimeFolder const& t, CaseInput const& in, std::ostream& log) {
    auto frame = dem::vtkio::readParticles(t.path / "particles.vtp");
    auto& p = frame.particles;
    p.setDensity(in.grains.density);
    std::optional<dem::ContactArrays> contacts;
    if (fs::exists(t.path / "contacts.vtp")) {
        contacts = dem::vtkio::readContacts(t.path / "contacts.vtp");
    } else {
        log << application << ": " << t.name << ": no contacts.vtp, so no coordination numbers (nan)\n";
    }
    try {
        auto profile = post::profileFrame(p, contacts ? &*contacts : nullptr, in.grains.box, in.grains.gravity, in.settings, t.value);
        return profile;
    } catch (std::invalid_argument const& e) {
        throw InputError(t.name + "/particles.vtp: cannot be analysed: " + e.what());
    }
}


void report(post::FrameProfile const& f, std::ostream& log) {
    double const d = f.means.meanDiameter;
    log << application << ": t = " << f.time << ": flow height " << formatNumber(f.extent.height() / d)
        << " <d>, boundary at " << formatNumber((f.regions.boundaryZ - f.extent.baseZ) / d) << " <d> above the base"
        << (f.regions.boundaryFound ? "" : " (no layer breaks the plug)") << ", solidFraction "
        << formatNumber(f.regions.solidFraction) << ", surface velocity " << formatNumber(f.surfaceVelocityNorm())
        << " sqrt(g <d>)\n";
}

void noteOpenDirections(post::FrameProfile const& f, std::ostream& log) {
    if (f.section.openX) {
        log << application << ": x is open (constant/domain): the cross-section uses the grains' extent in x, "
            << formatNumber(f.section.lengthX) << " m\n";
    }
    if (f.section.openY) {
        log << application << ": y is open (constant/domain): the cross-section uses the grains' extent in y, "
            << formatNumber(f.section.lengthY) << " m\n";
    }
}

void plotProfile(fs::path const& folder, double boundaryByD, std::string const& title, bool errors, std::ostream& log) {
    post::runPlotScript(application, "layerProfile.gp",
                        {(folder / "profile.dat").string(), folder.string(), formatNumber(boundaryByD), title,
                         errors ? "errors" : ""},
                        log);
}

/// -bagnold: the fit of each written profile, computed before anything is written.
struct BagnoldRequest {
    bool wanted = false;
    double exclusion = 2.0;  ///< in <d>
};

template <class Profile>
std::optional<post::BagnoldFit> fitIfWanted(Profile const& profile, BagnoldRequest const& request,
                                            std::string const& what) {
    if (!request.wanted) return std::nullopt;
    try {
        return post::fitBagnold(profile, request.exclusion);
    } catch (std::invalid_argument const& e) {
        throw InputError(what + ": -bagnold: " + e.what());
    }
}

void writeBagnold(fs::path const& folder, post::BagnoldFit const& fit, std::string const& location, bool errors,
                  bool plot, std::ostream& log) {
    post::bagnoldFitDictionary(fit).write(folder / "bagnoldFit", "bagnoldFit", location);
    dem::caseio::writeTable(folder / "bagnoldFit.dat", post::bagnoldCurveColumns(), post::bagnoldCurveRows(fit));
    log << application << ": Bagnold fit over " << formatNumber(fit.zFrom) << " to " << formatNumber(fit.zTo) << " <d> ("
        << fit.points << " layers, H = " << formatNumber(fit.flowHeight) << " <d>): exponent n = " << formatNumber(fit.exponent)
        << " +- " << formatNumber(fit.exponentError) << " (Bagnold: 1.5); with n = 3/2, A = " << formatNumber(fit.amplitude)
        << " +- " << formatNumber(fit.amplitudeError) << " sqrt(g <d>) / <d>^1.5 -> " << (folder / "bagnoldFit").string()
        << "\n";
    if (plot) {
        post::runPlotScript(application, "bagnoldFit.gp",
                            {(folder / "profile.dat").string(), (folder / "bagnoldFit.dat").string(), folder.string(),
                             "n = " + formatNumber(fit.exponent) + " +- " + formatNumber(fit.exponentError), errors ? "errors" : ""},
                            log);
    }
}

void writeProfile(CaseDirectory const& run, TimeFolder const& t, post::FrameProfile const& f, CaseInput const& in,
                  std::optional<post::BagnoldFit> const& bagnold, bool plot, std::ostream& log) {
    fs::path const folder = run.postProcessingDir(application, t.name);
    dem::caseio::writeTable(folder / "profile.dat", post::profileColumns(), post::profileRows(f, in.settings));
    post::regionsDictionary(f, in.settings).write(folder / "regions", "regions", "postProcessing/layerProfile/" + t.name);
    if (plot) {
        plotProfile(folder, (f.regions.boundaryZ - f.extent.baseZ) / f.means.meanDiameter, "t = " + t.name + " s", false, log);
    }
    if (bagnold) writeBagnold(folder, *bagnold, "postProcessing/layerProfile/" + t.name, false, plot, log);
}

void writeAverage(CaseDirectory const& run, std::vector<TimeFolder> const& times, post::ProfileAverage const& average,
                  std::optional<post::BagnoldFit> const& bagnold, CaseInput const& in, bool plot, std::ostream& log) {
    std::string const name = "average_" + times.front().name + "_" + times.back().name;
    fs::path const folder = run.postProcessingDir(application, name);
    dem::caseio::writeTable(folder / "profile.dat", post::averagedProfileColumns(), post::averagedProfileRows(average, in.settings));
    post::averagedRegionsDictionary(average, in.settings)
        .write(folder / "regions", "regions", "postProcessing/layerProfile/" + name);
    double const boundaryByD = (average.regions.boundaryZ - average.extent.baseZ) / average.means.meanDiameter;
    log << application << ": average of " << average.times.size() << " time folders (" << times.front().name << " to "
        << times.back().name << "): boundary at " << formatNumber(boundaryByD) << " <d>, solidFraction "
        << formatNumber(average.regions.solidFraction) << ", surface velocity " << formatNumber(average.surfaceVelocityNorm.mean)
        << " +- " << formatNumber(average.surfaceVelocityNorm.error) << " sqrt(g <d>) -> " << folder.string() << "\n";
    if (bagnold) writeBagnold(folder, *bagnold, "postProcessing/layerProfile/" + name, true, plot, log);
    if (plot) {
        plotProfile(folder, boundaryByD,
                    "average over t = " + times.front().name + " to " + times.back().name + " s", true, log);
    }
}

void writeTimeSeries(CaseDirectory const& run, std::vector<post::FrameProfile> const& frames, post::LayerProfileSettings const& settings,
                     std::optional<post::PlainTable> const& energy, bool plot, std::ostream& log) {
    fs::path const folder = run.postProcessingDir(application, "timeSeries");
    std::vector<std::vector<double>> rows;
    for (auto const& f : frames) rows.push_back(post::boundarySeriesRow(f, settings));
    dem::caseio::writeTable(folder / "boundary.dat", post::boundarySeriesColumns(), rows);
    fs::path const keFile = folder / "kineticEnergy.dat";
    if (energy) {
        dem::caseio::writeTable(keFile, post::kineticEnergyColumns(),
                                post::kineticEnergyRows(*energy, frames.front().time, frames.back().time));
    } else {
        fs::remove(keFile);  // an old one would no longer match the selection
        log << application << ": -timeSeries: no postProcessing/energy/energy.dat, so no kineticEnergy.dat\n";
    }
    log << application << ": time series of " << frames.size() << " time folders -> " << folder.string() << "\n";
    if (plot) {
        post::runPlotScript(application, "timeSeries.gp",
                            {(folder / "boundary.dat").string(), energy ? keFile.string() : "", folder.string()}, log);
    }
}

}  // namespace

int runLayerProfile(caseio::CaseDirectory const& run, LayerProfileOptions const& options, std::ostream& log) {
    bool const average = options.average, series = options.timeSeries, plot = options.plot;
    BagnoldRequest bagnold;
    bagnold.wanted = options.bagnold;
    if (options.bagnoldExclusion) {
        if (!bagnold.wanted) throw InputError("-bagnoldExclusion needs -bagnold");
        bagnold.exclusion = *options.bagnoldExclusion;
        if (!(bagnold.exclusion >= 0)) {
            throw InputError("-bagnoldExclusion must be >= 0 (in <d>), found " + formatNumber(bagnold.exclusion));
        }
    }
    if (bagnold.wanted && series && !average) throw InputError("-bagnold fits profiles: it does not go with -timeSeries alone");

    CaseInput in = readCase(run, log);
    if (options.criterion) {
        std::string const name = *options.criterion;
        auto const c = post::criterionNamed(name);
        if (!c) throw InputError("-criterion '" + name + "': expected one of neighbourRatio, plugVelocity, shearRate");
        in.settings.criterion = *c;
    }
    auto const times = run.select(options.times);
    for (auto const& t : times) {
        if (!fs::exists(t.path / "particles.vtp")) throw InputError(t.name + "/particles.vtp: missing");
    }
    if (average && times.size() < 2) {
        throw InputError("-average needs two time folders or more; selected: " + dem::caseio::listTimeNames(times));
    }
    std::optional<post::PlainTable> energy;
    fs::path const energyFile = run.root() / "postProcessing" / "energy" / "energy.dat";
    if (series && fs::exists(energyFile)) {
        energy = post::readPlainTable(energyFile, "postProcessing/energy/energy.dat");
        energy->requireFinite("time");
        energy->requireNonDecreasing("time");
    }

    std::vector<post::FrameProfile> frames;
    for (auto const& t : times) {
        frames.push_back(analyse(t, in, log));
        if (frames.size() == 1) noteOpenDirections(frames.front(), log);
    }

    // Every fit before any output, so a profile that cannot be fitted writes nothing.
    bool const perTime = !average && !series;
    std::vector<std::optional<post::BagnoldFit>> fits(frames.size());
    if (perTime) {
        for (std::size_t k = 0; k < frames.size(); ++k) fits[k] = fitIfWanted(frames[k], bagnold, times[k].name);
    }
    std::optional<post::ProfileAverage> averaged;
    std::optional<post::BagnoldFit> averageFit;
    if (average) {
        averaged = post::averageProfiles(frames, in.settings);
        averageFit = fitIfWanted(*averaged, bagnold, "the average of " + dem::caseio::listTimeNames(times));
    }

    run.removeStaleTemporaries();
    if (perTime) {
        for (std::size_t k = 0; k < times.size(); ++k) {
            report(frames[k], log);
            writeProfile(run, times[k], frames[k], in, fits[k], plot, log);
        }
    }
    if (average) writeAverage(run, times, *averaged, averageFit, in, plot, log);
    if (series) writeTimeSeries(run, frames, in.settings, energy, plot, log);
    return 0;
}


}  // namespace dem::tools
