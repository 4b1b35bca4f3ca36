// forcePdf's work (ForcePdfRun.hpp); the computing is in libs/post (ForcePdf.hpp, ForceSamples.hpp).

#include "dem/tools/ForcePdfRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/caseio/CaseDirectory.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/NumberFormat.hpp"
#include "dem/post/ForcePdf.hpp"
#include "dem/post/ForcePdfOutput.hpp"
#include "dem/post/ForcePdfSettings.hpp"
#include "dem/post/ForceSamples.hpp"
#include "dem/post/FrameProfile.hpp"
#include "dem/post/Gnuplot.hpp"
#include "dem/post/ProfileOutput.hpp"
#include "dem/vtkio/ContactFile.hpp"
#include "dem/vtkio/ParticleFile.hpp"
#include <filesystem>
#include <string>
#include <vector>
#include <ostream>

namespace dem::tools {

namespace {

using caseio::formatNumber;

namespace fs = std::filesystem;
using dem::caseio::CaseDirectory;
using dem::caseio::Dictionary;
using dem::caseio::InputError;
using dem::caseio::TimeFolder;
namespace post = dem::post;

constexpr char const* application = "forcePdf";

struct CaseInput {
    post::ForcePdfSettings settings;
    post::LayerProfileSettings layers;  ///< to find the regions where layerProfile has not
    bool hasLayerDict = false;
    dem::app::AnalysisCase grains;  ///< domain, g and density
};

CaseInput readCase(CaseDirectory const& run, std::ostream& log) {
    CaseInput in;
    in.settings = post::readForcePdfSettings(run.systemDict("forcePdfDict"), log);
    in.hasLayerDict = run.hasSystemDict("layerProfileDict");
    if (in.hasLayerDict) in.layers = post::readLayerProfileSettings(run.systemDict("layerProfileDict"), log);
    in.grains = dem::app::readAnalysisCase(run, application, "forces are normalised by <m> g", log);
    return in;
}

/// One time folder's contacts, sorted into the regions, and where the regions came from.
struct Frame {
    post::ForceSamples samples;
    post::SampleMeans means;
    double forceUnit = 0;
    post::RegionBounds bounds;
    bool fromLayerProfile = false;
};

Frame readFrame(CaseDirectory const& run, TimeFolder const& t, CaseInput const& in) {
    auto particles = dem::vtkio::readParticles(t.path / "particles.vtp");
    auto& p = particles.particles;
    p.setDensity(in.grains.density);
    auto const contacts = dem::vtkio::readContacts(t.path / "contacts.vtp");
    Frame f;
    try {
        f.means = post::sampleMeans(p);
        f.forceUnit = post::forceUnit(in.grains.gravity, f.means);
        fs::path const regions = run.root() / "postProcessing" / "layerProfile" / t.name / "regions";
        if (fs::exists(regions)) {
            f.bounds = post::readRegionBounds(regions, "postProcessing/layerProfile/" + t.name + "/regions");
            f.fromLayerProfile = true;
        } else {
            auto const profile = post::profileFrame(p, &contacts, in.grains.box, in.grains.gravity, in.layers, t.value);
            f.bounds = {profile.extent.baseZ, profile.regions.boundaryZ};
        }
        f.samples = post::splitByRegion(p, contacts, f.bounds.baseZ, f.bounds.boundaryZ, f.forceUnit);
    } catch (std::invalid_argument const& e) {
        throw InputError(t.name + ": cannot be analysed: " + e.what());
    }
    return f;
}


/// The summary: `stamp` (the time, or the times and boundaries of an average), then the rest.
Dictionary summary(Dictionary d, Frame const& f, post::ForceBins const& bins, post::RegionPdf const& solid,
                   post::RegionPdf const& fluid, CaseInput const& in) {
    d.set("meanMass", f.means.meanMass);
    d.set("meanDiameter", f.means.meanDiameter);
    d.set("gravity", in.grains.gravity);
    d.set("forceUnit", f.forceUnit);
    if (!d.found("boundaryZ")) {
        d.set("baseZ", f.bounds.baseZ);
        d.set("boundaryZ", f.bounds.boundaryZ);
        d.set("boundarySource", f.fromLayerProfile ? "layerProfile" : "computed");
    }
    d.set("binning", bins.binning == post::Binning::logarithmic ? "logarithmic" : "linear");
    d.set("bins", in.settings.bins);
    d.set("solid", post::regionSummaryDictionary(solid.summary));
    d.set("fluid", post::regionSummaryDictionary(fluid.summary));
    return d;
}

/// Writes the PDFs of `f` into postProcessing/forcePdf/<name>/.
void write(CaseDirectory const& run, std::string const& name, Frame const& f, Dictionary const& stamp,
           CaseInput const& in, bool plot, std::string const& title, std::ostream& log) {
    auto const bins = post::forceBins(f.samples, in.settings);
    auto const solid = post::regionPdf(f.samples.solid, bins);
    auto const fluid = post::regionPdf(f.samples.fluid, bins);
    fs::path const folder = run.postProcessingDir(application, name);
    post::writeForcePdfTables(folder, solid, fluid);
    summary(stamp, f, bins, solid, fluid, in).write(folder / "summary", "summary", "postProcessing/forcePdf/" + name);

    auto const& s = solid.summary;
    auto const& u = fluid.summary;
    log << application << ": " << title << ": " << s.contacts + u.contacts << " contacts, " << s.contacts
        << " solid-like and " << u.contacts << " fluid-like (boundary at z = " << formatNumber(f.bounds.boundaryZ) << " m, "
        << (f.fromLayerProfile ? "from layerProfile" : "computed") << "); <m> g = " << formatNumber(f.forceUnit)
        << " N; strongest compressive " << formatNumber(std::max(s.strongestCompressive.f, u.strongestCompressive.f))
        << ", tensile " << formatNumber(std::min(s.strongestTensile.f, u.strongestTensile.f)) << ", tangential "
        << formatNumber(std::max(s.strongestTangential.f, u.strongestTangential.f)) << " <m> g\n";
    for (auto const* region : {&solid, &fluid}) {
        if (region->summary.contacts == 0) {
            log << application << ": " << title << ": no contact in the " << (region == &solid ? "solid" : "fluid")
                << "-like region: its PDFs are zeros\n";
        }
    }
    if (plot) {
        post::runPlotScript(application, "forcePdf.gp",
                            {folder.string(), bins.binning == post::Binning::logarithmic ? "logarithmic" : "linear",
                             title},
                            log);
    }
}

}  // namespace

int runForcePdf(caseio::CaseDirectory const& run, ForcePdfOptions const& options, std::ostream& log) {
    bool const average = options.average, plot = options.plot;

    CaseInput const in = readCase(run, log);
    auto const times = run.select(options.times);
    for (auto const& t : times) {
        if (!fs::exists(t.path / "particles.vtp")) throw InputError(t.name + "/particles.vtp: missing");
        if (!fs::exists(t.path / "contacts.vtp")) {
            throw InputError(t.name + "/contacts.vtp: missing; forcePdf needs the contacts of every selected time "
                                      "(writeContacts yes; in system/controlDict)");
        }
    }
    std::vector<Frame> frames;
    bool computed = false;
    for (auto const& t : times) {
        frames.push_back(readFrame(run, t, in));
        computed = computed || !frames.back().fromLayerProfile;
    }
    if (computed) {
        log << application << ": regions found as layerProfile finds them (no postProcessing/layerProfile/<time>/"
            << "regions), with " << (in.hasLayerDict ? "system/layerProfileDict" : "the default nLayers 20, threshold 0.05")
            << "\n";
    }

    run.removeStaleTemporaries();
    if (!average) {
        for (std::size_t k = 0; k < times.size(); ++k) {
            Dictionary stamp("summary");
            stamp.set("time", times[k].value);
            write(run, times[k].name, frames[k], stamp, in, plot, "t = " + times[k].name + " s", log);
        }
        return 0;
    }
    // Pooled: every contact of every selected folder, each in its own folder's regions.
    Frame pooled = frames.front();
    std::vector<double> values, bases, boundaries;
    int fromLayerProfile = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        if (k > 0) pooled.samples.append(frames[k].samples);
        values.push_back(times[k].value);
        bases.push_back(frames[k].bounds.baseZ);
        boundaries.push_back(frames[k].bounds.boundaryZ);
        fromLayerProfile += frames[k].fromLayerProfile ? 1 : 0;
    }
    Dictionary stamp("summary");
    stamp.set("times", values);
    stamp.set("frames", static_cast<std::int64_t>(frames.size()));
    stamp.set("baseZ", bases);
    stamp.set("boundaryZ", boundaries);
    stamp.set("boundarySource", fromLayerProfile == static_cast<int>(frames.size()) ? "layerProfile"
                                : fromLayerProfile == 0                             ? "computed"
                                                                                    : "mixed");
    std::string const name = "average_" + times.front().name + "_" + times.back().name;
    write(run, name, pooled, stamp, in, plot, "t = " + times.front().name + " to " + times.back().name + " s", log);
    return 0;
}


}  // namespace dem::tools
