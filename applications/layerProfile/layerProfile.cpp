// layerProfile: velocity and packing profiles in nLayers layers from the top of the base to the
// free surface, and the solid-like / fluid-like boundary by the paper's 5 % rule (section 3.1);
// the computing is in libs/post (FrameProfile.hpp and what it includes).
//
//   layerProfile [-case DIR] [-time LIST | -latestTime] [-average] [-timeSeries] [-plot]
//                [-bagnold] [-bagnoldExclusion D]
//
// Every selected time folder is read and analysed before anything is written, so bad input
// writes nothing.

#include "dem/app/CaseSettings.hpp"
#include "dem/caseio/Arguments.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"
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

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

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

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", value);
    return buffer;
}

void report(post::FrameProfile const& f, std::ostream& log) {
    double const d = f.means.meanDiameter;
    log << application << ": t = " << f.time << ": flow height " << number(f.extent.height() / d)
        << " <d>, boundary at " << number((f.regions.boundaryZ - f.extent.baseZ) / d) << " <d> above the base"
        << (f.regions.boundaryFound ? "" : " (no layer breaks the plug)") << ", solidFraction "
        << number(f.regions.solidFraction) << ", surface velocity " << number(f.surfaceVelocityNorm())
        << " sqrt(g <d>)\n";
}

void noteOpenDirections(post::FrameProfile const& f, std::ostream& log) {
    if (f.section.openX) {
        log << application << ": x is open (constant/domain): the cross-section uses the grains' extent in x, "
            << number(f.section.lengthX) << " m\n";
    }
    if (f.section.openY) {
        log << application << ": y is open (constant/domain): the cross-section uses the grains' extent in y, "
            << number(f.section.lengthY) << " m\n";
    }
}

void plotProfile(fs::path const& folder, double boundaryByD, std::string const& title, bool errors, std::ostream& log) {
    post::runPlotScript(application, "layerProfile.gp",
                        {(folder / "profile.dat").string(), folder.string(), number(boundaryByD), title,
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
    log << application << ": Bagnold fit over " << number(fit.zFrom) << " to " << number(fit.zTo) << " <d> ("
        << fit.points << " layers, H = " << number(fit.flowHeight) << " <d>): exponent n = " << number(fit.exponent)
        << " +- " << number(fit.exponentError) << " (Bagnold: 1.5); with n = 3/2, A = " << number(fit.amplitude)
        << " +- " << number(fit.amplitudeError) << " sqrt(g <d>) / <d>^1.5 -> " << (folder / "bagnoldFit").string()
        << "\n";
    if (plot) {
        post::runPlotScript(application, "bagnoldFit.gp",
                            {(folder / "profile.dat").string(), (folder / "bagnoldFit.dat").string(), folder.string(),
                             "n = " + number(fit.exponent) + " +- " + number(fit.exponentError), errors ? "errors" : ""},
                            log);
    }
}

void writeProfile(CaseDirectory const& run, TimeFolder const& t, post::FrameProfile const& f, CaseInput const& in,
                  std::optional<post::BagnoldFit> const& bagnold, bool plot, std::ostream& log) {
    fs::path const folder = run.postProcessingDir(application, t.name);
    dem::caseio::writeTable(folder / "profile.dat", post::profileColumns(), post::profileRows(f));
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
    dem::caseio::writeTable(folder / "profile.dat", post::averagedProfileColumns(), post::averagedProfileRows(average));
    post::averagedRegionsDictionary(average, in.settings)
        .write(folder / "regions", "regions", "postProcessing/layerProfile/" + name);
    double const boundaryByD = (average.regions.boundaryZ - average.extent.baseZ) / average.means.meanDiameter;
    log << application << ": average of " << average.times.size() << " time folders (" << times.front().name << " to "
        << times.back().name << "): boundary at " << number(boundaryByD) << " <d>, solidFraction "
        << number(average.regions.solidFraction) << ", surface velocity " << number(average.surfaceVelocityNorm.mean)
        << " +- " << number(average.surfaceVelocityNorm.error) << " sqrt(g <d>) -> " << folder.string() << "\n";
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

int run(int argc, char* argv[]) {
    dem::caseio::CommandLine commandLine(
        {application,
         "Computes packing fraction, velocity, granular temperature and coordination profiles over nLayers equal "
         "layers from the top of the base to the free surface, and finds the solid-like / fluid-like boundary by the "
         "paper's 5 % rule (system/layerProfileDict -> postProcessing/layerProfile/<time>/profile.dat, regions).",
         true});
    commandLine.options().add_options()
        ("average", "average the selected time folders layer by layer, with standard errors, into "
                    "postProcessing/layerProfile/average_<first>_<last>/ (instead of one profile per time; "
                    "needs two folders or more)")
        ("timeSeries", "the boundary height, flow height, surface velocity and kinetic energy against time over "
                       "the selected folders, and normalizedKE from postProcessing/energy/energy.dat, into "
                       "postProcessing/layerProfile/timeSeries/ (instead of one profile per time)")
        ("plot", "draw PNGs with gnuplot from etc/plot/ beside the tables")
        ("bagnold", "fit the Bagnold profile v = A [H^1.5 - (H - z)^1.5], and v = vs - C (H - z)^n with n free, to "
                    "each profile written (with -average: to the average) over the bulk, into bagnoldFit and "
                    "bagnoldFit.dat beside it (bagnoldFit.png with -plot)")
        ("criterion", boost::program_options::value<std::string>()->value_name("NAME"),
         "the solid-like rule instead of layerProfileDict's `criterion`: neighbourRatio (a layer is solid-like while "
         "its velocity exceeds the one below by less than the threshold of it), plugVelocity (while it is within the "
         "threshold of the plug's mean), shearRate (while its shear rate is below the threshold of the largest)")
        ("bagnoldExclusion", boost::program_options::value<double>()->value_name("D"),
         "with -bagnold: the layers whose centres lie within D <d> of the base or of the free surface are left "
         "out of the fit (default 2)");
    if (!commandLine.parse(argc, argv, std::cout)) return 0;
    bool const average = commandLine.has("average"), series = commandLine.has("timeSeries"),
               plot = commandLine.has("plot");
    BagnoldRequest bagnold;
    bagnold.wanted = commandLine.has("bagnold");
    if (commandLine.has("bagnoldExclusion")) {
        if (!bagnold.wanted) throw InputError("-bagnoldExclusion needs -bagnold");
        bagnold.exclusion = commandLine.values()["bagnoldExclusion"].as<double>();
        if (!(bagnold.exclusion >= 0)) {
            throw InputError("-bagnoldExclusion must be >= 0 (in <d>), found " + number(bagnold.exclusion));
        }
    }
    if (bagnold.wanted && series && !average) throw InputError("-bagnold fits profiles: it does not go with -timeSeries alone");
    CaseDirectory const run(commandLine.caseDir());
    std::ostream& log = std::cout;

    CaseInput in = readCase(run, log);
    if (commandLine.has("criterion")) {
        std::string const name = commandLine.values()["criterion"].as<std::string>();
        auto const c = post::criterionNamed(name);
        if (!c) throw InputError("-criterion '" + name + "': expected one of neighbourRatio, plugVelocity, shearRate");
        in.settings.criterion = *c;
    }
    auto const times = run.select(commandLine.timeSelection());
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

}  // namespace

int main(int argc, char* argv[]) {
    return dem::caseio::guardedMain(application, [&] { return run(argc, argv); });
}
