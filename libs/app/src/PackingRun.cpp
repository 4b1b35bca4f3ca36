#include "dem/app/PackingRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/app/ContactLawSelection.hpp"
#include "dem/app/SceneIO.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/boundary/ServoWalls.hpp"
#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/InputFile.hpp"
#include "dem/setup/CompactionStages.hpp"
#include "dem/setup/GeometricCompaction.hpp"
#include "dem/setup/RandomPlacement.hpp"
#include "dem/setup/SizeDistribution.hpp"
#include "dem/solver/TimeLoop.hpp"
#include "dem/vtkio/ParticleFile.hpp"

#include <chrono>
#include <stdexcept>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <ostream>

namespace dem::app {

namespace fs = std::filesystem;
using caseio::Dictionary;
using caseio::InputError;
using caseio::Range;

namespace {

struct PackingSettings {
    Index grains = 0;
    double dMin = 0.0, dMax = 0.0;
    double confiningStress = 0.0;
    double compactionStress = 0.0;  ///< stage 1 target [Pa]; unloaded to confiningStress after
    std::uint64_t seed = 1;
    double compactionFriction = 0.0;
    Eigen::Vector3d boxShape{1.0, 1.0, 1.0};
    double initialPackingFraction = 0.3;
    double geometricPackingFraction = 0.0;  ///< 0: to jamming when frictionless, else 0.55
    double geometricTolerance = 5e-4;       ///< largest overlap over d_min after each projection
    double deltaT = 1.2e-7;
    double wallSpeed = 0.5;
    double responseTime = 2e-5;
    double integralTime = 2e-4;
    double unloadingTime = 1e-3;
    double dragTime = 1e-4;
    double stressTolerance = 0.1;
    double kineticEnergyThreshold = 1e-4;
    double checkInterval = 1e-4;
    double maxTime = 0.2;
    bool binary = true;
};

/// The machine's memory in bytes (0 where it cannot be told).
double physicalMemoryBytes() {
    long const pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

PackingSettings readPackingSettings(caseio::CaseDirectory const& run, GranularProperties const& granular, std::ostream& log) {
    Dictionary const d = run.systemDict("packGeneratorDict");
    PackingSettings s;
    s.grains = d.integer("nGrains", Range::closed(1, 5e7));
    s.dMin = d.scalar("dMin", Range::positive());
    s.dMax = d.scalar("dMax", Range::positive());
    if (s.dMax < s.dMin) throw d.errorAt("dMax", "'dMax' must be >= 'dMin'");
    if (s.dMax > 1e3 * s.dMin) {
        throw d.errorAt("dMax", "'dMax' " + d.valueText("dMax") + " is more than 1000 times 'dMin' " + d.valueText("dMin") +
                                    ": no packing of this tool spans three decades of sizes; check the units");
    }
    s.confiningStress = d.scalar("confiningStress", Range::positive());
    // Stage 1 compacts at a stress whose overlaps are about 1e-3 d_min (P d_min / k_n = 1e-3), where
    // the grains rearrange sqrt(compactionStress / confiningStress) times faster; stage 2 unloads to
    // confiningStress (docs/performance-log.md, "Sample preparation": the packing fraction this gives against a direct compaction).
    s.compactionStress = d.scalarOr("compactionStress", std::max(s.confiningStress, 1e-3 * granular.stiffnessAt(0.5 * s.dMin) / s.dMin),
                                    Range::positive());
    if (s.compactionStress < s.confiningStress) {
        throw d.errorAt("compactionStress", "'compactionStress' must be >= 'confiningStress' (the packing is unloaded to it)");
    }
    s.seed = static_cast<std::uint64_t>(d.integerOr("seed", 1, Range::nonNegative()));
    s.compactionFriction = d.scalarOr("compactionFriction", 0.0, Range::nonNegative());
    s.boxShape = d.vectorOr("boxShape", Eigen::Vector3d(1, 1, 1));
    if (!(s.boxShape.minCoeff() > 0.0)) throw d.errorAt("boxShape", "'boxShape' needs three lengths > 0 (ratios x:y:z)");
    s.initialPackingFraction = d.scalarOr("initialPackingFraction", 0.3, Range::open(0.0, 0.45));
    s.geometricPackingFraction =
        d.scalarOr("geometricPackingFraction", s.compactionFriction == 0.0 ? 0.58 : 0.55, Range::open(0.0, 0.75));
    s.geometricTolerance = d.scalarOr("geometricTolerance", 5e-4, Range::open(0.0, 0.1));
    s.deltaT = d.scalarOr("deltaT", 1.2e-7, Range::positive());
    s.wallSpeed = d.scalarOr("wallSpeed", 0.5, Range::positive());
    s.responseTime = d.scalarOr("responseTime", 2e-5, Range::positive());
    s.integralTime = d.scalarOr("integralTime", 10.0 * s.responseTime, Range::nonNegative());
    s.dragTime = d.scalarOr("dragTime", 1e-4, Range::nonNegative());
    s.unloadingTime = d.scalarOr("unloadingTime", 1e-3, Range::nonNegative());
    s.stressTolerance = d.scalarOr("stressTolerance", 0.1, Range::open(0.0, 1.0));
    s.kineticEnergyThreshold = d.scalarOr("kineticEnergyThreshold", 1e-4, Range::positive());
    s.checkInterval = d.scalarOr("checkInterval", 1e-4, Range::positive());
    s.maxTime = d.scalarOr("maxTime", 0.2, Range::positive());
    s.binary = d.choiceOr("writeFormat", "binary", {"binary", "ascii"}) == "binary";
    if (s.deltaT > s.maxTime) {
        throw d.errorAt("deltaT", "'deltaT' " + std::to_string(s.deltaT) + " s is longer than maxTime " + std::to_string(s.maxTime) +
                                      " s: the compaction would not make one step");
    }
    if (s.checkInterval > s.maxTime) {
        throw d.errorAt("checkInterval", "'checkInterval' " + std::to_string(s.checkInterval) + " s is longer than maxTime " +
                                             std::to_string(s.maxTime) + " s: the compaction could never be seen to converge");
    }
    // About 1 kB a grain while compacting: refuse what this machine cannot hold, before allocating.
    if (double const bytes = 1024.0 * static_cast<double>(s.grains), memory = physicalMemoryBytes(); memory > 0 && bytes > 0.8 * memory) {
        throw d.errorAt("nGrains", "'nGrains' " + std::to_string(s.grains) + " needs about " + std::to_string(bytes / 1e9) +
                                       " GB of memory; this machine has " + std::to_string(memory / 1e9) + " GB");
    }
    d.warnUnknown(log);
    return s;
}

}  // namespace

void checkPackGeneratorDict(caseio::CaseDirectory const& run, std::ostream& log) {
    GranularProperties const g = run.hasConstantDict("granularProperties") ? readGranularProperties(run, log) : GranularProperties{};
    (void)readPackingSettings(run, g, log);
}

int runPackGenerator(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, PackingOptions const& options) {
    auto const wallStart = std::chrono::steady_clock::now();
    GranularProperties granular = readGranularProperties(run, log);
    PackingSettings const s = readPackingSettings(run, granular, log);
    fs::path const target = run.constantDir() / "packing";
    caseio::requireWritablePlace(run.root(), target / "particles.vtp");
    if (fs::exists(target / "particles.vtp") && !options.overwrite) {
        throw InputError("constant/packing/particles.vtp exists; run with -overwrite to replace it");
    }

    // Diameters, and a box of the requested shape at the initial packing fraction.
    setup::Random random(s.seed);
    auto const diameters = setup::volumeUniformDiameters(static_cast<std::size_t>(s.grains), s.dMin, s.dMax, random);
    double solidVolume = 0.0;
    for (double d : diameters) solidVolume += std::numbers::pi / 6.0 * d * d * d;
    double const scale = std::cbrt(solidVolume / s.initialPackingFraction / s.boxShape.prod());
    Eigen::Vector3d const lengths = scale * s.boxShape;
    if (lengths.minCoeff() < 2.0 * s.dMax) {
        throw InputError("system/packGeneratorDict: the box (" + std::to_string(lengths.minCoeff()) +
                         " m at its narrowest) is narrower than two grains; raise nGrains or change boxShape");
    }
    log << "packGenerator: " << s.grains << " grains, d in [" << s.dMin << ", " << s.dMax << "] m uniform by volume, seed "
        << s.seed << "; box " << lengths.transpose() << " m at packing fraction " << s.initialPackingFraction << "\n"
        << std::flush;

    solver::Scene scene;
    try {
        scene.particles = setup::randomPlacement(diameters, Eigen::Vector3d::Zero(), lengths, random);
    } catch (std::runtime_error const& e) {
        throw InputError(std::string("system/packGeneratorDict: initialPackingFraction ") + std::to_string(s.initialPackingFraction) +
                         " is too dense to place the grains at random (" + e.what() + ")");
    }
    scene.particles.setDensity(granular.density);
    log << "Random placement done in "
        << std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count() << " s\n";
    Eigen::Vector3d boxUpper = lengths;
    auto lastLine = std::chrono::steady_clock::now();
    auto const geometricProgress = [&](setup::GeometricCompactionResult const& r) {
        auto const now = std::chrono::steady_clock::now();
        if (options.quiet || std::chrono::duration<double>(now - lastLine).count() < 5.0) return;
        lastLine = now;
        char line[200];
        std::snprintf(line, sizeof line, "geometric start: packing fraction %.4f after %d inflations, %d sweeps, wall %.0f s\n",
                      r.packingFraction, r.inflations, r.projections, std::chrono::duration<double>(now - wallStart).count());
        log << line << std::flush;
    };
    auto const geometric = setup::compactGeometrically(scene.particles, Eigen::Vector3d::Zero(), boxUpper,
                                                       s.geometricPackingFraction, s.geometricTolerance, geometricProgress);
    {
        char line[300];
        std::snprintf(line, sizeof line,
                      "Geometric compaction: packing fraction %.4f (%s) after %d inflations and %d projection sweeps, "
                      "largest overlap %.2g d_min, in %.1f s\n",
                      geometric.packingFraction, geometric.jammed ? "jammed" : "target reached", geometric.inflations,
                      geometric.projections, geometric.largestOverlap,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count());
        log << line << std::flush;
    }

    boundary::ServoWalls walls;
    walls.lower.setZero();
    walls.upper = boxUpper;
    // A jammed geometric start is already dense: the walls go straight to their stiffness regime.
    if (geometric.jammed) walls.holding = {true, true, true};
    walls.stiffness = granular.stiffnessAt(0.5 * s.dMin);
    walls.damping = granular.dampingAt(0.5 * s.dMin);
    walls.targetStress = s.compactionStress;
    walls.maxSpeed = s.wallSpeed;
    walls.responseTime = s.responseTime;
    walls.dragTime = s.dragTime;
    walls.deadband = 0.5 * s.stressTolerance;
    walls.restartBand = s.stressTolerance;
    walls.integralTime = s.integralTime;

    solver::RunControl rc;
    rc.deltaT = s.deltaT;
    rc.endStep = std::llround(s.maxTime / s.deltaT);
    rc.energyEvery = std::max<Index>(1, std::llround(s.checkInterval / s.deltaT));
    rc.skin = 0.1 * s.dMin;
    rc.progressSeconds = options.quiet ? 1e300 : 5.0;
    rc.maxEnergyGain = 0.0;  // the moving walls do work that the energy check does not count
    rc.settingsFile = "system/packGeneratorDict";
    rc.limitsAreKeywords = false;

    granular.friction = s.compactionFriction;  // the friction used while compacting
    bool converged = false;
    double simulated = 0.0;
    Index steps = 0;
    Eigen::Vector3d stress = Eigen::Vector3d::Zero();
    double coordination = 0.0, packingFraction = 0.0, normalizedKE = 0.0;
    Eigen::Vector3d lower, upper;
    double stage1Time = 0.0, stage1Fraction = 0.0;
    setup::CompactionStages stages({s.compactionStress, s.confiningStress, s.stressTolerance, s.kineticEnergyThreshold});
    solver::Scene* const scenePtr = &scene;
    try {
        withDryContactLaw(granular, [&](auto const& law) {
            using Law = std::decay_t<decltype(law)>;
            solver::TimeLoop<Law, boundary::ServoWalls> loop(law, rc, *scenePtr, walls);
            loop.sortGrainsInSpace(true);  // cache locality: the packing keeps its ids, not its order
            auto const mobile = static_cast<double>(scenePtr->particles.mobileCount());
            solver::Observers observers;
            observers.stopWhen = [&](solver::EnergySample const& e) {
                auto& w = loop.walls();
                stress = w.meanStress();
                w.resetAverages();
                packingFraction = solidVolume / w.volume();
                coordination = 2.0 * static_cast<double>(e.contacts) / mobile;
                normalizedKE = e.normalizedKE;
                double const stageTarget = w.targetStress;
                auto const action = stages.check(stress, stageTarget, w.holding[0] && w.holding[1] && w.holding[2], e.normalizedKE);
                if (action == setup::CompactionStages::Action::unload) {
                    char line[300];
                    std::snprintf(line, sizeof line,
                                  "Stage 1 done at t = %.4g s: packing fraction %.4f, coordination %.3f at %.4g Pa; "
                                  "unloading to %.4g Pa over %.3g s\n",
                                  loop.time(), packingFraction, coordination, stageTarget, s.confiningStress, s.unloadingTime);
                    log << line << std::flush;
                    stage1Time = loop.time();
                    stage1Fraction = packingFraction;
                    w.unloadTo(s.confiningStress, s.unloadingTime);
                    return false;
                }
                converged = action == setup::CompactionStages::Action::done;
                return converged;
            };
            observers.progress = [&](solver::Progress const& pr) {
                char line[400];
                std::snprintf(line, sizeof line,
                              "compaction t = %.4g s  step %lld  phi %.4f  stress (%.4g %.4g %.4g) Pa  KE* %.3g  Z %.2f"
                              "  wall %.0f s  %.3g particle-steps/s\n",
                              pr.time, static_cast<long long>(pr.step), packingFraction, stress[0], stress[1], stress[2],
                              normalizedKE, coordination, pr.wallSeconds, pr.particleStepsPerSecond);
                log << line << std::flush;
            };
            loop.run(observers);
            simulated = loop.time();
            steps = loop.step();
            lower = loop.walls().lower;
            upper = loop.walls().upper;
            // Of the box written (the walls move once more after the last check, the step that writes).
            packingFraction = solidVolume / loop.walls().volume();
        });
    } catch (solver::NumericalFailure const& failure) {
        err << "packGenerator: " << failure.what() << "; nothing was written.\n";
        return 3;
    }
    double const wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    char line[400];
    std::snprintf(line, sizeof line,
                  "Compaction %s after %.4g s (%lld steps): packing fraction %.4f, wall stresses (%.5g %.5g %.5g) Pa for "
                  "%.5g Pa, coordination number %.3f, KE* %.3g; wall-clock %.1f s\n",
                  converged ? "converged" : "stopped at maxTime (NOT converged)", simulated, static_cast<long long>(steps),
                  packingFraction, stress[0], stress[1], stress[2], s.confiningStress, coordination, normalizedKE,
                  wallSeconds);
    log << line;
    if (!converged) {
        err << "packGenerator: the compaction did not converge within maxTime " << s.maxTime
            << " s; raise maxTime or stressTolerance in system/packGeneratorDict; nothing was written.\n";
        return 3;
    }

    // Write constant/packing whole or not at all.
    fs::create_directories(run.constantDir());
    caseio::AtomicDirectory folder(target);
    auto& p = scene.particles;
    vtkio::FrameInfo info;
    vtkio::writeParticles(folder.staging() / "particles.vtp", p, info,
                          s.binary ? vtkio::WriteFormat::binary : vtkio::WriteFormat::ascii);
    Dictionary report("constant/packing/packingReport");
    report.set("nGrains", static_cast<std::int64_t>(p.size()));
    report.set("seed", static_cast<std::int64_t>(s.seed));
    report.set("packingFraction", packingFraction);
    report.set("wallStress", Eigen::Vector3d(stress));
    report.set("confiningStress", s.confiningStress);
    report.set("compactionStress", s.compactionStress);
    report.set("compactionStressTime", stage1Time);
    report.set("compactionStressPackingFraction", stage1Fraction);
    report.set("coordinationNumber", coordination);
    report.set("compactionFriction", s.compactionFriction);
    report.set("boxMin", Eigen::Vector3d(lower));
    report.set("boxMax", Eigen::Vector3d(upper));
    report.set("meanDiameter", sampleMeans(p).meanDiameter);
    report.set("simulatedTime", simulated);
    report.set("steps", static_cast<std::int64_t>(steps));
    report.set("wallClockTime", wallSeconds);
    report.write(folder.staging() / "packingReport", "packingReport", "constant/packing");
    folder.commit();
    log << "Wrote constant/packing/particles.vtp and constant/packing/packingReport\n";
    return 0;
}

}  // namespace dem::app
