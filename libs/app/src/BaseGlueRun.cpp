#include "dem/app/BaseGlueRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/app/ContactLawSelection.hpp"
#include "dem/app/SceneIO.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/neighbour/VerletList.hpp"
#include "dem/setup/RoughBase.hpp"
#include "dem/solver/TimeLoop.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace dem::app {

namespace fs = std::filesystem;
using caseio::Dictionary;
using caseio::InputError;
using caseio::Range;

namespace {

struct GlueSettings {
    double baseDiameter = 0.0;  ///< 0: the largest grain of the packing
    double baseSpacing = 1.05;
    double baseJitter = 0.025;
    std::uint64_t seed = 1;
    double gap = 0.0;           ///< between the base tops and the sample's bottom [m], 0: 0.02 d_min
    double kineticEnergyThreshold = 1e-4;
    double minSettlingTime = 5e-3;
    double maxSettlingTime = 0.2;
    double deltaT = 1.2e-7;
    double checkInterval = 1e-4;
    double seamTolerance = 0.01;  ///< largest overlap across the seam, over d_min
};

GlueSettings readGlueSettings(caseio::CaseDirectory const& run, std::ostream& log) {
    Dictionary const d = run.systemDict("baseGlueDict");
    GlueSettings s;
    s.baseDiameter = d.scalarOr("baseDiameter", 0.0, Range::nonNegative());
    s.baseSpacing = d.scalarOr("baseSpacing", 1.05, Range::closed(1.0, 2.0));
    s.baseJitter = d.scalarOr("baseJitter", 0.5 * (s.baseSpacing - 1.0), Range::nonNegative());
    if (s.baseJitter > 0.5 * (s.baseSpacing - 1.0) + 1e-12) {
        throw d.errorAt("baseJitter", "'baseJitter' may be at most (baseSpacing - 1)/2, or base grains would overlap");
    }
    s.seed = static_cast<std::uint64_t>(d.integerOr("seed", 1, Range::nonNegative()));
    s.gap = d.scalarOr("gap", 0.0, Range::nonNegative());
    s.kineticEnergyThreshold = d.scalarOr("kineticEnergyThreshold", 1e-4, Range::positive());
    s.minSettlingTime = d.scalarOr("minSettlingTime", 5e-3, Range::nonNegative());
    s.maxSettlingTime = d.scalarOr("maxSettlingTime", 0.2, Range::positive());
    s.deltaT = d.scalarOr("deltaT", 1.2e-7, Range::positive());
    s.checkInterval = d.scalarOr("checkInterval", 1e-4, Range::positive());
    s.seamTolerance = d.scalarOr("seamTolerance", 0.01, Range::positive());
    if (s.minSettlingTime > s.maxSettlingTime) {
        throw d.errorAt("minSettlingTime", "'minSettlingTime' " + d.valueText("minSettlingTime") + " s is longer than maxSettlingTime " +
                                               std::to_string(s.maxSettlingTime) + " s: the settling could never stop");
    }
    if (s.deltaT > s.maxSettlingTime) {
        throw d.errorAt("deltaT", "'deltaT' " + d.valueText("deltaT") + " s is longer than maxSettlingTime " +
                                      std::to_string(s.maxSettlingTime) + " s: the settling would not make one step");
    }
    d.warnUnknown(log);
    return s;
}

/// The largest overlap, over d_min, among the pairs that meet across a periodic seam.
double largestSeamOverlap(ParticleArrays const& p, Box const& box) {
    neighbour::VerletList list(0.0, 1e-3 * 2.0 * p.radius.minCoeff());
    list.build(p, box);
    double worst = 0.0;
    list.forEachPair([&](Index i, Index j, std::size_t) {
        Eigen::Vector3d const direct = p.position.col(i) - p.position.col(j);
        Eigen::Vector3d const image = box.minimumImage(direct);
        if ((direct - image).squaredNorm() == 0.0) return;  // not across a seam
        worst = std::max(worst, p.radius[i] + p.radius[j] - image.norm());
    });
    return worst / (2.0 * p.radius.minCoeff());
}

}  // namespace

void checkBaseGlueDict(caseio::CaseDirectory const& run, std::ostream& log) { (void)readGlueSettings(run, log); }

int runBaseGlue(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, BaseGlueOptions const& options) {
    auto const wallStart = std::chrono::steady_clock::now();
    GlueSettings s = readGlueSettings(run, log);
    GranularProperties const granular = readGranularProperties(run, log);
    GravitySettings const gravity = readGravity(run, log);
    fs::path const packingFile = run.constantDir() / "packing" / "particles.vtp";
    if (!fs::exists(packingFile)) {
        throw InputError("constant/packing/particles.vtp: missing; run packGenerator first");
    }
    Dictionary const report = Dictionary::read(run.constantDir() / "packing" / "packingReport", "constant/packing/packingReport");
    Eigen::Vector3d const boxMin = report.vector("boxMin");
    Eigen::Vector3d const boxMax = report.vector("boxMax");
    if (!((boxMax - boxMin).minCoeff() > 0.0) || !(boxMax - boxMin).allFinite()) {
        std::ostringstream m;
        m << "constant/packing/packingReport: boxMin and boxMax span " << (boxMax - boxMin).transpose()
          << " m; the base needs a box with sides > 0; run packGenerator again";
        throw InputError(m.str());
    }
    if (!options.overwrite && (fs::exists(run.root() / "0") || fs::exists(run.constantDir() / "domain"))) {
        throw InputError("0/ or constant/domain exists; run with -overwrite to replace them");
    }

    auto sample = vtkio::readParticles(packingFile).particles;
    double const dMin = 2.0 * sample.radius.minCoeff();
    if (s.baseDiameter == 0.0) s.baseDiameter = 2.0 * sample.radius.maxCoeff();
    if (s.gap == 0.0) s.gap = 0.02 * dMin;
    if (double const height = boxMax.z() - boxMin.z(); s.gap > height) {
        std::ostringstream m;
        m << "system/baseGlueDict: gap " << s.gap << " m is more than the packing's height " << height
          << " m (constant/packing/packingReport): the sample would fall further than its own height onto the base";
        throw InputError(m.str());
    }
    // The base's grains, counted before they are made: a row finer than a hundredth of the
    // smallest grain is no rough base, and would not fit in memory.
    if (double const count = (boxMax.x() - boxMin.x()) / s.baseDiameter * (boxMax.y() - boxMin.y()) / s.baseDiameter;
        s.baseDiameter < 0.01 * dMin || !(count < 1e8)) {
        std::ostringstream m;
        m << "system/baseGlueDict: baseDiameter " << s.baseDiameter << " m is below a hundredth of the smallest grain ("
          << dMin << " m): about " << count << " base grains; use a diameter near the grains'";
        throw InputError(m.str());
    }
    Box const box{boxMax.x() - boxMin.x(), boxMax.y() - boxMin.y()};

    // The sample, its walls gone: x and y from the box's corner (periodic), its bottom just above
    // the tops of the base grains.
    double bottom = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < sample.size(); ++i) bottom = std::min(bottom, sample.position(2, i) - sample.radius[i]);
    for (Index i = 0; i < sample.size(); ++i) {
        sample.position.col(i) -= Eigen::Vector3d(boxMin.x(), boxMin.y(), bottom - s.baseDiameter - s.gap);
        sample.position.col(i) = box.wrap(sample.position.col(i));
        sample.velocity.col(i).setZero();
        sample.angularVelocity.col(i).setZero();
        sample.fixed[static_cast<std::size_t>(i)] = 0;
    }
    double const seam = largestSeamOverlap(sample, box);
    setup::Random random(s.seed);
    GrainId firstId = 0;
    for (auto gid : sample.id) firstId = std::max(firstId, gid + 1);
    auto const base = [&] {
        try {
            return setup::roughBase(box.periodX, box.periodY, s.baseDiameter, s.baseSpacing, s.baseJitter, random, firstId);
        } catch (std::invalid_argument const&) {
            std::ostringstream m;
            m << "system/baseGlueDict: a row of base grains of baseDiameter " << s.baseDiameter << " m (spacing "
              << s.baseSpacing << ") does not fit the packing's period " << box.periodX << " x " << box.periodY
              << " m (constant/packing/packingReport); lower baseDiameter or make a wider packing";
            throw InputError(m.str());
        }
    }();
    double const hole = setup::widestHole(base, box.periodX, box.periodY);
    char line[512];
    std::snprintf(line, sizeof line,
                  "baseGlue: periodic box %.6g x %.6g m; %lld sample grains; rough base of %lld glued grains of %.4g m "
                  "(spacing %.3g d, jitter %.3g d), widest hole %.3g d_min; largest overlap across the seam %.3g d_min "
                  "(tolerance %.3g)\n",
                  box.periodX, box.periodY, static_cast<long long>(sample.size()), static_cast<long long>(base.size()),
                  s.baseDiameter, s.baseSpacing, s.baseJitter, hole / dMin, seam, s.seamTolerance);
    log << line;
    if (hole >= dMin) {
        throw InputError("system/baseGlueDict: the rough base leaves a hole of " + std::to_string(hole / dMin) +
                         " d_min, wider than the smallest grain; lower baseSpacing or baseJitter, or raise baseDiameter");
    }
    if (seam > s.seamTolerance) {
        log << "The seam overlap is beyond the tolerance: the settling relaxes it (its final value is reported)\n";
    }

    solver::Scene scene;
    auto& p = scene.particles;
    p.resize(sample.size() + base.size());
    for (Index i = 0; i < sample.size(); ++i) {
        p.position.col(i) = sample.position.col(i);
        p.radius[i] = sample.radius[i];
        p.id[static_cast<std::size_t>(i)] = sample.id[static_cast<std::size_t>(i)];
    }
    for (Index k = 0; k < base.size(); ++k) {
        Index const i = sample.size() + k;
        p.position.col(i) = base.position.col(k);
        p.radius[i] = base.radius[k];
        p.id[static_cast<std::size_t>(i)] = base.id[static_cast<std::size_t>(k)];
        p.fixed[static_cast<std::size_t>(i)] = 1;
    }
    p.setDensity(granular.density);
    scene.box = box;
    scene.gravity = boundary::Gravity::inclined(gravity.magnitude, 0.0);  // perpendicular to the base
    CapillaryProperties const capillary = readCapillaryProperties(run, sampleMeans(p).meanDiameter, log);

    ControlSettings control;
    if (run.hasSystemDict("controlDict")) {
        std::ostringstream ignored;
        control = readControl(run, ignored);
    }
    solver::RunControl rc;
    rc.deltaT = s.deltaT;
    rc.endStep = std::llround(s.maxSettlingTime / s.deltaT);
    rc.energyEvery = std::max<Index>(1, std::llround(s.checkInterval / s.deltaT));
    rc.skin = 0.1 * dMin;
    rc.progressSeconds = options.quiet ? 1e300 : 5.0;
    rc.settingsFile = "system/baseGlueDict";
    rc.limitsAreKeywords = false;
    Index const minSteps = std::llround(s.minSettlingTime / s.deltaT);

    bool settled = false;
    double settleTime = 0.0, finalKE = 0.0;
    std::size_t contacts = 0, bridges = 0;
    TimeFolderWriter writer(run, control);
    try {
        withContactLaw(granular, capillary, [&](auto const& law) {
            using Law = std::decay_t<decltype(law)>;
            solver::TimeLoop<Law> loop(law, rc, scene);
            loop.sortGrainsInSpace(true);  // cache locality; 0/ keeps the ids, not the packing's order
            solver::Observers observers;
            observers.stopWhen = [&](solver::EnergySample const& e) {
                finalKE = e.normalizedKE;
                settled = e.step >= minSteps && e.normalizedKE < s.kineticEnergyThreshold;
                return settled;
            };
            observers.write = [&](solver::Frame const& f) {
                settleTime = f.time;
                if (!settled) return;  // an unsettled sample is not written
                contacts = f.contacts.size();
                // 0/: the start of the flow, at time 0 and step 0.
                writer(solver::Frame{f.particles, f.contactForce, f.contacts, f.box, 0.0, 0, 0.0, 0});
            };
            observers.progress = [&](solver::Progress const& pr) {
                std::snprintf(line, sizeof line,
                              "settling t = %.4g s  step %lld  KE* %.3g  contacts %zu  bridges %zu  wall %.0f s  %.3g "
                              "particle-steps/s\n",
                              pr.time, static_cast<long long>(pr.step), pr.normalizedKE, pr.contacts, pr.bridges, pr.wallSeconds,
                              pr.particleStepsPerSecond);
                log << line << std::flush;
            };
            loop.run(observers);
            bridges = loop.neighbours().bridgeCount();
        });
    } catch (solver::NumericalFailure const& failure) {
        err << "baseGlue: " << failure.what() << "; nothing was written.\n";
        return 3;
    }
    if (settled) writeDomain(run, box);
    double const wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    std::snprintf(line, sizeof line,
                  "Settling %s after %.4g s: KE* %.3g (threshold %.3g), %zu interacting pairs, %zu liquid bridges; "
                  "largest overlap across the seam now %.3g d_min; wall-clock %.1f s\n",
                  settled ? "done" : "stopped at maxSettlingTime (NOT settled)", settleTime, finalKE, s.kineticEnergyThreshold,
                  contacts, bridges, largestSeamOverlap(p, box), wallSeconds);
    log << line;
    if (!settled) {
        err << "baseGlue: the sample did not settle within maxSettlingTime " << s.maxSettlingTime
            << " s; raise maxSettlingTime or kineticEnergyThreshold in system/baseGlueDict; nothing was written\n";
        return 3;
    }
    log << "Wrote 0/ and constant/domain\n";
    return 0;
}

}  // namespace dem::app
