#include "dem/app/FlowRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/app/ContactLawSelection.hpp"
#include "dem/app/SceneIO.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/app/StabilityReport.hpp"
#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/InputFile.hpp"
#include "dem/caseio/Table.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <unordered_map>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dem::app {

namespace fs = std::filesystem;
using caseio::InputError;

namespace {

std::string listTimes(std::vector<caseio::TimeFolder> const& times) {
    std::string s;
    for (auto const& t : times) s += (s.empty() ? "" : ", ") + t.name;
    return s.empty() ? "none" : s;
}

std::string duration(double seconds) {
    char buffer[64];
    if (!std::isfinite(seconds)) return "?";
    auto const s = static_cast<long long>(seconds + 0.5);
    if (s >= 3600) std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
    else if (s >= 60) std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
    else std::snprintf(buffer, sizeof buffer, "%llds", s);
    return buffer;
}

/// postProcessing/energy/energy.dat, kept consistent with the time folders: on a restart the rows
/// after the start time (from a run that went further) are dropped before new ones are appended.
class EnergyFile {
public:
    EnergyFile(fs::path const& file, double startTime)
        : table_(file, {"time", "kineticEnergy", "normalizedKE", "contacts", "bridges", "rotationalEnergy"}) {
        table_.discardRowsAfter(startTime);
        std::ifstream in(file);
        std::string line;
        while (std::getline(in, line)) {
            if (!line.empty() && line[0] != '#') empty_ = false;
        }
    }
    bool empty() const { return empty_; }
    void append(solver::EnergySample const& e) {
        table_.append({e.time, e.kineticEnergy, e.normalizedKE, static_cast<double>(e.contacts),
                       static_cast<double>(e.bridges), e.rotationalEnergy});
    }

private:
    caseio::TableAppender table_;
    bool empty_ = true;
};

Index stepsFor(double interval, double dt, std::string const& what, std::ostream& log) {
    auto const steps = std::max<long long>(1, std::llround(interval / dt));
    if (std::abs(static_cast<double>(steps) * dt - interval) > 1e-6 * interval) {
        log << "Warning: " << what << " " << interval << " s is not a whole number of time steps; using " << steps
            << " steps (" << static_cast<double>(steps) * dt << " s)\n";
    }
    return steps;
}

/// Realization `seed` of an ensemble (FlowRunOptions::perturb): v *= 1 + 1e-12 u per component of
/// every mobile grain, u = 2 r - 1 with r the top 53 bits of a 64-bit Mersenne twister (the same
/// numbers on every platform, unlike std::uniform_real_distribution).
void perturbVelocities(ParticleArrays& p, long long seed, std::ostream& log) {
    constexpr double relative = 1e-12;
    std::mt19937_64 random(static_cast<std::uint64_t>(seed));
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
        for (int d = 0; d < 3; ++d) {
            double const u = 2.0 * std::ldexp(static_cast<double>(random() >> 11), -53) - 1.0;
            p.velocity(d, i) *= 1.0 + relative * u;
        }
    }
    log << "Realization " << seed << ": the start velocities perturbed by up to " << relative
        << " of themselves (-perturb; leave it out to restart this realization)\n";
}

/// The start's overlaps, checked before anything is written: a pair (at least one of them mobile)
/// overlapping by more than `limit` of the smaller radius would stop the run at its first step
/// (or, for coincident centres, leave the contact normal undefined), so it is bad input of the
/// time folder. A cell grid of width 2 R_max keeps this O(N).
void checkInitialOverlaps(ParticleArrays const& p, Box const& box, double limit, std::string const& folder) {
    Index const n = p.size();
    double const cell = 2.0 * p.radius.maxCoeff();
    auto cellsAlong = [&](double period) { return period > 0.0 ? std::max<long long>(1, static_cast<long long>(period / cell)) : 0; };
    long long const nx = cellsAlong(box.periodX), ny = cellsAlong(box.periodY);
    auto index = [&](double x, double period, long long count) -> long long {
        if (count > 0) return std::min(count - 1, static_cast<long long>(x / (period / static_cast<double>(count))));
        return static_cast<long long>(std::clamp(std::floor(x / cell), -1e15, 1e15));
    };
    auto wrapIndex = [](long long i, long long count) { return count > 0 ? ((i % count) + count) % count : i; };
    struct Key {
        long long x, y, z;
        bool operator==(Key const&) const = default;
    };
    struct KeyHash {
        std::size_t operator()(Key const& k) const {
            return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
        }
    };
    std::unordered_map<Key, std::vector<Index>, KeyHash> cells;
    std::vector<Key> keyOf(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) {
        Eigen::Vector3d const r = box.wrap(p.position.col(i));
        Key const k{index(r.x(), box.periodX, nx), index(r.y(), box.periodY, ny), index(r.z(), 0.0, 0)};
        keyOf[static_cast<std::size_t>(i)] = k;
        cells[k].push_back(i);
    }
    double worst = 0.0;
    Index worstI = -1, worstJ = -1, count = 0;
    std::vector<Key> around;
    for (Index i = 0; i < n; ++i) {
        Key const k = keyOf[static_cast<std::size_t>(i)];
        around.clear();
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dz = -1; dz <= 1; ++dz) {
                    Key const m{wrapIndex(k.x + dx, nx), wrapIndex(k.y + dy, ny), k.z + dz};
                    if (std::find(around.begin(), around.end(), m) == around.end()) around.push_back(m);
                }
        for (Key const& m : around) {
            auto const found = cells.find(m);
            if (found == cells.end()) continue;
            for (Index const j : found->second) {
                if (j <= i) continue;
                if (p.fixed[static_cast<std::size_t>(i)] != 0 && p.fixed[static_cast<std::size_t>(j)] != 0) continue;
                double const distance = box.minimumImage(p.position.col(i) - p.position.col(j)).norm();
                double const ratio = (p.radius[i] + p.radius[j] - distance) / std::min(p.radius[i], p.radius[j]);
                if (ratio > limit) {
                    ++count;
                    if (ratio > worst) {
                        worst = ratio;
                        worstI = i;
                        worstJ = j;
                    }
                }
            }
        }
    }
    if (count > 0) {
        std::ostringstream s;
        s << folder << "/particles.vtp: grains " << p.id[static_cast<std::size_t>(worstI)] << " and "
          << p.id[static_cast<std::size_t>(worstJ)] << " overlap by " << worst << " of the smaller radius"
          << (count > 1 ? " (" + std::to_string(count) + " pairs beyond the limit)" : std::string())
          << ", beyond maxOverlap " << limit
          << " (system/controlDict): the run would fail at its first step; move the grains apart";
        throw InputError(s.str());
    }
}

/// The start's masses and speeds, checked before anything is written: a grain whose mass is
/// not a finite positive number, or that would cross more than the smallest radius in one step
/// (it would pass through grains before any contact could be seen; the run's own speed check,
/// maxStepTravel, is far stricter), is bad input of the time folder.
void checkInitialState(ParticleArrays const& p, ControlSettings const& control, GranularProperties const& granular,
                       std::string const& folder) {
    double const minRadius = p.radius.minCoeff();
    for (Index i = 0; i < p.size(); ++i) {
        auto const id = p.id[static_cast<std::size_t>(i)];
        if (!(p.mass[i] > 0.0) || !std::isfinite(p.mass[i]) || !std::isfinite(1.0 / p.mass[i])) {
            std::ostringstream s;
            s << folder << "/particles.vtp: grain " << id << " of radius " << p.radius[i] << " m has a mass of " << p.mass[i]
              << " kg with rho " << granular.density
              << " (constant/granularProperties), which is not a usable number; check the units";
            throw InputError(s.str());
        }
        if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
        double const travel = p.velocity.col(i).norm() * control.deltaT / minRadius;
        double const spin = p.angularVelocity.col(i).norm() * p.radius[i] * control.deltaT / minRadius;
        if (travel > 1.0 || spin > 1.0) {
            bool const moves = travel >= spin;
            std::ostringstream s;
            s.precision(3);
            s << folder << "/particles.vtp: grain " << id << (moves ? " moves at " : " spins at ")
              << (moves ? p.velocity.col(i).norm() : p.angularVelocity.col(i).norm()) << (moves ? " m/s" : " rad/s") << ", "
              << std::max(travel, spin) << " of the smallest radius per step with deltaT " << control.deltaT
              << " s (system/controlDict): more than one radius a step, it would pass through grains unseen; check the units";
            throw InputError(s.str());
        }
    }
}

}  // namespace

int runFlowSolver(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, FlowRunOptions const& options) {
    run.removeStaleTemporaries();
    ControlSettings const control = readControl(run, log);
    GranularProperties const granular = readGranularProperties(run, log);
    GravitySettings const gravity = readGravity(run, log);
    Box const box = readDomain(run, log);

    auto const times = run.times();
    if (times.empty()) {
        throw InputError(run.root().string() +
                         ": no time folder to start from (expected 0/particles.vtp, written by baseGlue or by hand)");
    }
    caseio::TimeFolder start = times.back();
    if (control.startFrom == "startTime") {
        bool found = false;
        for (auto const& t : times) {
            if (std::abs(t.value - control.startTime) <= 1e-9 * std::max(1.0, std::abs(control.startTime))) {
                start = t;
                found = true;
            }
        }
        if (!found) {
            std::ostringstream s;
            s << "system/controlDict: startTime " << control.startTime << " has no time folder; available: " << listTimes(times);
            throw InputError(s.str());
        }
    }
    log << "Starting from time folder " << start.name << "\n";

    solver::Scene scene = readScene(start, box, log);
    auto& p = scene.particles;
    p.setDensity(granular.density);
    scene.gravity = boundary::Gravity::inclined(gravity.magnitude, gravity.inclination);
    double const dMean = sampleMeans(p).meanDiameter;
    CapillaryProperties const capillary = readCapillaryProperties(run, dMean, log);
    double const dt = control.deltaT;

    // Minimum image needs every interaction shorter than half a period.
    double const range = capillary.interactionRange(p.radius.maxCoeff());
    for (auto [period, axis] : {std::pair{box.periodX, "x"}, std::pair{box.periodY, "y"}}) {
        if (period > 0.0 && period <= 2.0 * range) {
            std::ostringstream s;
            s << "constant/domain: the period in " << axis << " (" << period
              << " m) must exceed twice the largest interaction range 2 R_max + d_rupt = " << range
              << " m (nearest-image periodicity)";
            throw InputError(s.str());
        }
    }

    // The capillary pull holds touching grains at an overlap of pull / kn (of the smaller radius:
    // kappa sqrt(R_i R_j) / (kn R_j), worst for the largest on the smallest): a cohesion that
    // would hold them beyond maxOverlap fails the run at the first bridged contact.
    if (capillary.wet()) {
        double const held = capillary.kappa / granular.normalStiffness * std::sqrt(p.radius.maxCoeff() / p.radius.minCoeff());
        if (held > control.maxOverlap) {
            std::ostringstream s;
            s.precision(3);
            s << "constant/capillaryProperties: the capillary pull (kappa " << capillary.kappa
              << " N/m) holds touching grains at an overlap of " << held << " of the smaller radius against kn "
              << granular.normalStiffness << " N/m (constant/granularProperties), beyond maxOverlap " << control.maxOverlap
              << " (system/controlDict): lower the cohesion or stiffen the contacts";
            throw InputError(s.str());
        }
    }
    checkInitialOverlaps(p, box, control.maxOverlap, start.name);
    checkInitialState(p, control, granular, start.name);
    if (options.perturb > 0) perturbVelocities(p, options.perturb, log);

    // The clock: keep the origin of the uninterrupted run unless dt was changed since.
    double const fileTime = start.value;
    if (std::abs(scene.timeAt(scene.step, dt) - fileTime) > 1e-9 * std::max(1.0, std::abs(fileTime)) + 0.5 * dt) {
        scene.originTime = fileTime;
        scene.originStep = scene.step;
    }
    double const t0 = scene.timeAt(scene.step, dt);
    if (control.endTime < t0 - 0.5 * dt) {
        std::ostringstream s;
        s << "system/controlDict: endTime " << control.endTime << " is before the start time " << start.name;
        throw InputError(s.str());
    }

    double const steps = (control.endTime - t0) / dt;
    if (control.endTime > t0 && std::llround(steps) == 0) {
        std::ostringstream s;
        s << "system/controlDict: endTime " << control.endTime << " is less than half a step (deltaT " << dt
          << " s) after the start time " << start.name << ": the run would not make one step";
        throw InputError(s.str());
    }
    if (steps > 1e13) {
        std::ostringstream s;
        s << "system/controlDict: endTime " << control.endTime << " with deltaT " << dt << " s is " << steps
          << " steps from the start time " << start.name << " (at most 1e13): check deltaT's units";
        throw InputError(s.str());
    }

    if (auto const inTheWay = run.filesNamedLikeTimes(t0, control.endTime + dt); !inTheWay.empty()) {
        throw InputError((run.root() / inTheWay.front()).string() +
                         ": a file named like a time folder that this run would write; move it away (nothing was written)");
    }

    solver::RunControl rc;
    rc.deltaT = dt;
    rc.endStep = scene.step + std::llround(steps);
    bool const writeByTime = control.writeControl != "timeStep";
    if (writeByTime) {
        // At the step nearest each multiple of writeInterval: no drift where it is no whole number of steps.
        rc.writeTimeInterval = control.writeInterval;
        rc.writeEvery = std::max<Index>(1, std::llround(control.writeInterval / dt));
    } else {
        rc.writeEvery = static_cast<Index>(control.writeInterval);
    }
    rc.energyEvery = control.energyInterval > 0.0 ? stepsFor(control.energyInterval, dt, "energyInterval", log)
                                                  : std::max<Index>(1, rc.writeEvery / 10);
    rc.progressSeconds = options.quiet ? 1e300 : control.progressInterval;
    rc.dampingVelocity = control.dampingVelocity;
    rc.skin = control.skinFactor * 2.0 * p.radius.minCoeff();
    rc.maxOverlapRatio = control.maxOverlap;
    rc.maxStepTravel = control.maxStepTravel;
    rc.maxEnergyGain = control.maxEnergyGain;

    Index const mobile = p.mobileCount();
    log << "Grains: " << p.size() << " (" << mobile << " mobile, " << p.size() - mobile << " fixed), <d> = " << dMean
        << " m, period (" << box.periodX << " " << box.periodY << ") m, gravity " << gravity.magnitude << " m/s^2 at "
        << gravity.inclination << " deg\n";
    if (capillary.wet()) {
        log << "Liquid bridges (richefeu): kappa = " << capillary.kappa << " N/m, V_b = " << capillary.bridgeVolume
            << " m^3, d_rupt = " << capillary.ruptureDistance() << " m, eta = " << capillary.viscosity
            << " Pa s, delta_0 = " << capillary.roughness << " m"
            << (capillary.viscosity == 0.0 ? " (viscous force off)" : "") << "\n";
    } else {
        log << "Dry contacts (model none): the kernel has no capillary code\n";
    }
    log << "Damping velocity: "
        << (control.dampingVelocity == integrate::DampingVelocity::predicted ? "predicted (v_{n+1/2} + dt/2 F_n/m)"
                                                                             : "lagged (v_{n+1/2})")
        << "; Verlet skin " << rc.skin << " m\n";
    reportStability(p, granular, capillary, dt, log);
#ifdef _OPENMP
    // `threads N` fixes the team: more threads than cores wait at every step's barriers for those
    // off a core (two 2-thread runs on two cores went 8x slower, docs/user/parallel.md).
    if (int const cores = omp_get_num_procs(); control.threads > cores) {
        log << "Warning: system/controlDict: threads " << control.threads << " is more than the " << cores
            << " core(s) this run may use: each step's threads will wait for those off a core (several times slower); "
               "threads 0 takes OMP_NUM_THREADS (all cores)\n";
    }
#endif
    log << "Running from t = " << t0 << " s (step " << scene.step << ") to endTime " << control.endTime << " s: "
        << rc.endStep - scene.step << " steps, a time folder every " << rc.writeEvery << " steps";
    if (writeByTime) log << " (at the step nearest each multiple of " << control.writeInterval << " s)";
    log << "\n"
        << std::flush;

    // Every output in a place it can go, before the first is written.
    fs::path const energyFile = run.root() / "postProcessing" / "energy" / "energy.dat";
    for (fs::path const& output : {energyFile, run.root() / "particles.pvd", run.root() / "contacts.pvd"}) {
        caseio::requireWritablePlace(run.root(), output);
    }
    EnergyFile energy(energyFile, t0);
    // A run killed between renaming a time folder into place and updating the collections left
    // them one folder behind: bring them up to date now that the input is known to be good.
    updateCollections(run);
    TimeFolderWriter writer(run, control);
    solver::Observers observers;
    observers.write = [&](solver::Frame const& f) {
        writer(f);
        log << "Wrote time folder " << writer.lastWritten() << "\n" << std::flush;
    };
    observers.energy = [&](solver::EnergySample const& e) { energy.append(e); };
    observers.progress = [&](solver::Progress const& pr) {
        char line[512];
        std::snprintf(line, sizeof line,
                      "t = %.6g s  step %lld/%lld  KE* %.4g  contacts %zu  bridges %zu  h_max/d_min %.3g  wall %s  %.3g"
                      " particle-steps/s  left %s\n",
                      pr.time, static_cast<long long>(pr.step), static_cast<long long>(pr.endStep), pr.normalizedKE,
                      pr.contacts, pr.bridges, pr.overlapOverMinDiameter, duration(pr.wallSeconds).c_str(),
                      pr.particleStepsPerSecond, duration(pr.secondsLeft).c_str());
        log << line << std::flush;
    };

    try {
        withContactLaw(granular, capillary, [&](auto const& law) {
            using Law = std::decay_t<decltype(law)>;
            solver::TimeLoop<Law> loop(law, rc, scene);
            loop.setThreads(control.threads);
            loop.sortGrainsInSpace(control.sortGrains);
            loop.run(observers, energy.empty());
            auto const& phases = loop.phaseTimes();
            double total = 0.0;
            for (double s : phases.seconds) total += s;
            log << "Phase times:";
            for (std::size_t k = 0; k < phases.seconds.size(); ++k) {
                char cell[96];
                std::snprintf(cell, sizeof cell, " %s %.3g s (%.0f%%)", solver::PhaseTimes::names[k], phases.seconds[k],
                              total > 0 ? 100.0 * phases.seconds[k] / total : 0.0);
                log << cell;
            }
            log << "; neighbour list built " << loop.neighbours().buildCount() << " times\n";
        });
    } catch (solver::NumericalFailure const& failure) {
        err << "wetFlowSolver: " << failure.what() << ". The last good time folder is "
            << (writer.lastWritten().empty() ? start.name : writer.lastWritten()) << "; no partial time folder was left.\n";
        return 3;
    }
    log << "End: reached t = " << scene.timeAt(scene.step, dt) << " s (endTime " << control.endTime << " s, step " << scene.step
        << "); last time folder " << writer.lastWritten() << "\n";
    return 0;
}

}  // namespace dem::app
