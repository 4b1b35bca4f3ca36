#include "dem/app/FlowRun.hpp"

#include "dem/app/CaseSettings.hpp"
#include "dem/app/ContactLawSelection.hpp"
#include "dem/app/Decomposition.hpp"
#include "dem/app/InstructionSet.hpp"
#include "dem/app/Parallel.hpp"
#include "dem/app/SceneIO.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/app/StabilityReport.hpp"
#include "dem/caseio/AtomicFile.hpp"
#include "dem/caseio/GuardedMain.hpp"
#include "dem/caseio/InputError.hpp"
#include "dem/caseio/InputFile.hpp"
#include "dem/caseio/Table.hpp"
#include "dem/solver/TimeLoop.hpp"
#include "dem/vtkio/Collection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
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

std::vector<std::string> energyColumns() {
    return {"time", "kineticEnergy", "normalizedKE", "contacts", "bridges", "rotationalEnergy"};
}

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
        : table_(file, energyColumns()) {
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

/// The overlap (of the smaller radius) at which a Hertz contact balances the capillary pull of two
/// touching grains, the largest on the smallest: kappa sqrt(R_i R_j) = k_H h^(3/2).
double heldOverlapHertz(GranularProperties const& granular, double kappa, double largest, double smallest) {
    auto const law = makePart(std::type_identity<contact::HertzSpringDashpot>{}, granular);
    double const pull = kappa * std::sqrt(largest * smallest);
    return std::pow(pull / law.constants(largest, smallest)[0], 2.0 / 3.0) / smallest;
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

/// The case's settings that every start needs.
struct FlowCase {
    ControlSettings control;
    GranularProperties granular;
    GravitySettings gravity;
    Box box;
};

FlowCase readFlowCase(caseio::CaseDirectory const& run, std::ostream& log) {
    return {readControl(run, log), readGranularProperties(run, log), readGravity(run, log), readDomain(run, log)};
}

/// The time folder to start from among `times` (those of the folder `where`): the latest, or
/// startTime's (startFrom startTime).
caseio::TimeFolder chooseStart(std::vector<caseio::TimeFolder> const& times, ControlSettings const& control, fs::path const& where) {
    if (times.empty()) {
        throw InputError(where.string() +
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
    return start;
}

/// What the run needs besides the scene, once its start is checked.
struct FlowStart {
    CapillaryProperties capillary;
    solver::RunControl rc;
    double t0 = 0.0;
};

/// The scene's masses, the capillary law, the start's checks, the clock, the run's control and
/// the start-up report; `writesTo` is the case whose time folders the run writes.
FlowStart prepareStart(caseio::CaseDirectory const& run, caseio::CaseDirectory const& writesTo, FlowCase const& flow,
                       solver::Scene& scene, caseio::TimeFolder const& start, std::ostream& log, FlowRunOptions const& options) {
    ControlSettings const& control = flow.control;
    GranularProperties const& granular = flow.granular;
    GravitySettings const& gravity = flow.gravity;
    Box const& box = flow.box;
    auto& p = scene.particles;
    p.setDensity(granular.density);
    scene.gravity = boundary::Gravity::inclined(gravity.magnitude, gravity.inclination);
    double const dMean = sampleMeans(p).meanDiameter;
    CapillaryProperties const capillary = readCapillaryProperties(run, dMean, log);
    double const dt = control.deltaT;

    // Minimum image needs every interaction shorter than half a period.
    double const range = interactionRange(granular, capillary, p.radius.maxCoeff());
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
        double const held = granular.hertz()
                                ? heldOverlapHertz(granular, capillary.kappa, p.radius.maxCoeff(), p.radius.minCoeff())
                                : capillary.kappa / granular.normalStiffness * std::sqrt(p.radius.maxCoeff() / p.radius.minCoeff());
        if (held > control.maxOverlap) {
            std::ostringstream s;
            s.precision(3);
            s << "constant/capillaryProperties: the capillary pull (kappa " << capillary.kappa
              << " N/m) holds touching grains at an overlap of " << held << " of the smaller radius against "
              << (granular.hertz() ? "the Hertz contact of youngModulus " + std::to_string(granular.youngModulus) + " Pa"
                                   : "kn " + std::to_string(granular.normalStiffness) + " N/m")
              << " (constant/granularProperties), beyond maxOverlap " << control.maxOverlap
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

    if (auto const inTheWay = writesTo.filesNamedLikeTimes(t0, control.endTime + dt); !inTheWay.empty()) {
        throw InputError((writesTo.root() / inTheWay.front()).string() +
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
        log << "Liquid bridges (" << capillary.model << "): kappa = " << capillary.kappa << " N/m, V_b = " << capillary.bridgeVolume
            << " m^3, d_rupt = " << capillary.ruptureDistance() << " m, eta = " << capillary.viscosity
            << " Pa s, delta_0 = " << capillary.roughness << " m"
            << (capillary.viscosity == 0.0 ? " (viscous force off)" : "") << "\n";
    } else {
        log << "Dry contacts (model none): the kernel has no capillary code\n";
    }
    log << "Contact law: normalModel " << granular.normalModel << ", tangentialModel " << granular.tangentialModel
        << ", rollingModel " << granular.rollingModel;
    if (granular.rollingModel != "none") log << " (mu_r = " << granular.rollingFriction << ")";
    log << ", capillary model " << capillary.model << (capillary.wet() && capillary.viscosity > 0.0 ? " with its viscous force" : "")
        << "\n";
    log << "Damping velocity: "
        << (control.dampingVelocity == integrate::DampingVelocity::predicted ? "predicted (v_{n+1/2} + dt/2 F_n/m)"
                                                                             : "lagged (v_{n+1/2})")
        << "; Verlet skin " << rc.skin << " m\n";
    log << "Instruction set: " << instructionSetDescription() << "\n";
    reportStability(p, granular, capillary, dt, log, 0.5, control.maxOverlap);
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

    return {capillary, rc, t0};
}

void logPhaseTimes(solver::PhaseTimes const& phases, long long builds, std::size_t pairs, std::ostream& log) {
    double total = 0.0;
    for (double s : phases.seconds) total += s;
    log << "Phase times:";
    for (std::size_t k = 0; k < phases.seconds.size(); ++k) {
        char cell[96];
        std::snprintf(cell, sizeof cell, " %s %.3g s (%.0f%%)", solver::PhaseTimes::names[k], phases.seconds[k],
                      total > 0 ? 100.0 * phases.seconds[k] / total : 0.0);
        log << cell;
    }
    log << "; neighbour list built " << builds << " times, " << pairs << " pairs listed at the last build";
}

std::function<void(solver::Progress const&)> progressLine(std::ostream& log) {
    return [&log](solver::Progress const& pr) {
        char line[512];
        std::snprintf(line, sizeof line,
                      "t = %.6g s  step %lld/%lld  KE* %.4g  contacts %zu  bridges %zu  h_max/d_min %.3g  wall %s  %.3g"
                      " particle-steps/s  left %s\n",
                      pr.time, static_cast<long long>(pr.step), static_cast<long long>(pr.endStep), pr.normalizedKE,
                      pr.contacts, pr.bridges, pr.overlapOverMinDiameter, duration(pr.wallSeconds).c_str(),
                      pr.particleStepsPerSecond, duration(pr.secondsLeft).c_str());
        log << line << std::flush;
    };
}

/// A scene as bytes for Parallel::allGather, and back (appended to `into`).
template <class T>
void putBytes(std::string& out, T const* data, std::size_t count) {
    out.append(reinterpret_cast<char const*>(data), count * sizeof(T));
}
template <class T>
void getBytes(std::string const& in, std::size_t& at, T* data, std::size_t count) {
    if (at + count * sizeof(T) > in.size()) throw std::runtime_error("gathered scene shorter than its header says");
    if (count > 0) std::memcpy(data, in.data() + at, count * sizeof(T));
    at += count * sizeof(T);
}

std::string packScene(solver::Scene const& scene) {
    auto const& p = scene.particles;
    auto const& h = scene.history;
    std::int64_t const header[3] = {p.size(), h.size(), h.rolling ? 1 : 0};
    std::string out;
    putBytes(out, header, 3);
    for (Eigen::Matrix3Xd const* m : {&p.position, &p.velocity, &p.angularVelocity, &p.force, &p.torque}) {
        putBytes(out, m->data(), static_cast<std::size_t>(m->size()));
    }
    putBytes(out, p.radius.data(), static_cast<std::size_t>(p.size()));
    putBytes(out, p.id.data(), p.id.size());
    putBytes(out, p.fixed.data(), p.fixed.size());
    putBytes(out, h.ids.data(), h.ids.size());
    putBytes(out, h.normalForce.data(), static_cast<std::size_t>(h.normalForce.size()));
    putBytes(out, h.tangentialForce.data(), static_cast<std::size_t>(h.tangentialForce.size()));
    putBytes(out, h.tangentialSpring.data(), static_cast<std::size_t>(h.tangentialSpring.size()));
    putBytes(out, h.bridge.data(), h.bridge.size());
    if (h.rolling) putBytes(out, h.rollingTorque.data(), static_cast<std::size_t>(h.rollingTorque.size()));
    return out;
}

void appendScene(std::string const& in, solver::Scene& into) {
    std::size_t at = 0;
    std::int64_t header[3];
    getBytes(in, at, header, 3);
    auto& p = into.particles;
    auto& h = into.history;
    Index const n0 = p.size(), n = header[0], m0 = h.size(), m = header[1];
    ParticleArrays q = p;
    p.resize(n0 + n);
    for (Eigen::Matrix3Xd ParticleArrays::*f :
         {&ParticleArrays::position, &ParticleArrays::velocity, &ParticleArrays::angularVelocity, &ParticleArrays::force,
          &ParticleArrays::torque}) {
        (p.*f).leftCols(n0) = (q.*f);
        getBytes(in, at, (p.*f).col(n0).data(), static_cast<std::size_t>(3 * n));
    }
    p.radius.head(n0) = q.radius;
    getBytes(in, at, p.radius.data() + n0, static_cast<std::size_t>(n));
    std::copy(q.id.begin(), q.id.end(), p.id.begin());
    getBytes(in, at, p.id.data() + n0, static_cast<std::size_t>(n));
    std::copy(q.fixed.begin(), q.fixed.end(), p.fixed.begin());
    getBytes(in, at, p.fixed.data() + n0, static_cast<std::size_t>(n));
    ContactArrays old = h;
    h.resize(m0 + m);
    std::copy(old.ids.begin(), old.ids.end(), h.ids.begin());
    getBytes(in, at, h.ids.data() + m0, static_cast<std::size_t>(m));
    h.normalForce.head(m0) = old.normalForce;
    getBytes(in, at, h.normalForce.data() + m0, static_cast<std::size_t>(m));
    h.tangentialForce.leftCols(m0) = old.tangentialForce;
    getBytes(in, at, h.tangentialForce.data() + 3 * m0, static_cast<std::size_t>(3 * m));
    h.tangentialSpring.leftCols(m0) = old.tangentialSpring;
    getBytes(in, at, h.tangentialSpring.data() + 3 * m0, static_cast<std::size_t>(3 * m));
    std::copy(old.bridge.begin(), old.bridge.end(), h.bridge.begin());
    getBytes(in, at, h.bridge.data() + m0, static_cast<std::size_t>(m));
    h.rollingTorque.leftCols(m0) = old.rollingTorque;  // the new columns are zero (ContactArrays::resize)
    if (header[2] != 0) {
        getBytes(in, at, h.rollingTorque.data() + 3 * m0, static_cast<std::size_t>(3 * m));
        h.rolling = true;
    }
}

/// The subdomain's own grains and the pairs it owns (solver::ownsPair) of a frame of its arrays.
solver::Frame ownPart(solver::Frame const& f, ParticleArrays& grains, Eigen::Matrix3Xd& force, ContactArrays& pairs) {
    auto const& p = f.particles;
    std::vector<Index> own;
    for (Index i = 0; i < p.size(); ++i) {
        if (!solver::isGhost(p.fixed[static_cast<std::size_t>(i)])) own.push_back(i);
    }
    auto const n = static_cast<Index>(own.size());
    grains.resize(n);
    force.resize(3, n);
    for (Index k = 0; k < n; ++k) {
        Index const i = own[static_cast<std::size_t>(k)];
        copyGrain(p, i, grains, k);
        force.col(k) = f.contactForce.col(i);
    }
    std::vector<Index> mine;
    auto const& c = f.contacts;
    for (Index k = 0; k < c.size(); ++k) {
        auto const& ids = c.ids[static_cast<std::size_t>(k)];
        if (solver::ownsPair(p, p.find(ids[0]), p.find(ids[1]))) mine.push_back(k);
    }
    auto const m = static_cast<Index>(mine.size());
    pairs.resize(m);
    for (Index k = 0; k < m; ++k) copyPair(c, mine[static_cast<std::size_t>(k)], pairs, k);
    return solver::Frame{grains, force, pairs, f.box, f.time, f.step, f.originTime, f.originStep, &f.particles};
}

/// wetFlowSolver -parallel: this rank's subdomain of a decomposed case (docs/user/parallel.md).
/// The checks of the start run on every rank over the whole scene, gathered, so that each rank
/// reaches the serial run's settings, messages and decisions; rank 0 reports and writes the
/// case's own outputs.
int runFlowSolverParallel(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err,
                          FlowRunOptions const& options, Parallel& parallel) {
    int const rank = parallel.rank(), ranks = parallel.size();
    bool const root = rank == 0;
    std::ostringstream elsewhere;  // the other ranks' report goes nowhere
    std::ostream& out = root ? log : elsewhere;
    try {
        FlowCase flow;
        caseio::TimeFolder start;
        solver::Scene local;
        std::optional<caseio::CaseDirectory> processor;
        parallel.agreeOn([&] {
            if (root) run.removeStaleTemporaries();
            flow = readFlowCase(run, out);
            if (!fs::exists(run.root() / "system" / "decomposeParDict")) {
                throw InputError("system/decomposeParDict: missing; -parallel runs a decomposed case: write it "
                                 "(numberOfSubdomains N; method simple; n (nx ny 1);) and run decomposeCase first");
            }
            caseio::Dictionary const dict = run.systemDict("decomposeParDict");
            auto const n = dict.integer("numberOfSubdomains", caseio::Range::closed(1, 1 << 20));
            if (n != ranks) {
                throw dict.errorAt("numberOfSubdomains", "'numberOfSubdomains' " + std::to_string(n) + " but the run has " +
                                                            std::to_string(ranks) + " ranks (mpirun -np " +
                                                            std::to_string(ranks) + "): run as many as the case has subdomains");
            }
            fs::path const folder = processorDir(run, rank);
            if (!fs::is_directory(folder)) {
                throw InputError(folder.string() + ": missing; decompose the case first (decomposeCase, " +
                                 std::to_string(ranks) + " subdomains)");
            }
            processor.emplace(folder);
            processor->removeStaleTemporaries();  // each rank its own folder
            start = chooseStart(processor->times(), flow.control, processor->root());
        });
        // Every processor folder starts from the same time.
        {
            auto const names = parallel.allGather(start.name);
            parallel.agreeOn([&] {
                for (int k = 0; k < ranks; ++k) {
                    if (names[static_cast<std::size_t>(k)] != names[0]) {
                        throw InputError(processorDir(run, k).string() + ": starts from time " + names[static_cast<std::size_t>(k)] +
                                         ", processor0 from " + names[0] +
                                         (flow.control.startFrom == "startTime" ? "" : " (its latest)") +
                                         ": the processor folders are of different runs or decompositions (decompose the case "
                                         "again: decomposeCase -force), or a run stopped while its ranks were writing (remove "
                                         "the newer time folder)");
                    }
                }
            });
        }
        out << "Starting from time folder " << start.name << " of processor0 ... processor" << ranks - 1 << "\n";
        parallel.agreeOn([&] { local = readScene(start, flow.box, out, false); });

        // The whole scene on every rank, for the serial run's checks and settings.
        solver::Scene whole;
        {
            auto const parts = parallel.allGather(packScene(local));
            for (auto const& part : parts) appendScene(part, whole);
            whole.box = local.box;
            whole.hasForces = local.hasForces;
            whole.step = local.step;
            whole.originTime = local.originTime;
            whole.originStep = local.originStep;
        }
        FlowStart begin;
        Decomposition cut;
        double ghostWidth = 0.0;
        std::string const label = "processor*/" + start.name;
        parallel.agreeOn([&] {
            auto& p = whole.particles;
            if (p.empty()) throw InputError(label + "/particles.vtp: hold no grains");
            if (p.mobileCount() == 0) throw InputError(label + "/particles.vtp: every grain is fixed; nothing can flow");
            std::unordered_map<GrainId, int> seen;
            for (Index i = 0; i < p.size(); ++i) {
                if (!seen.emplace(p.id[static_cast<std::size_t>(i)], 0).second) {
                    throw InputError(label + "/particles.vtp: grain " + std::to_string(p.id[static_cast<std::size_t>(i)]) +
                                     " is in two processor folders; decompose the case again (decomposeCase -force)");
                }
            }
            checkHistory(whole, label + "/contacts.vtp");
            // perturbVelocities draws along the grains' order: in id order here, the same on any cut.
            if (options.perturb > 0) {
                std::vector<Index> order(static_cast<std::size_t>(p.size()));
                std::iota(order.begin(), order.end(), Index{0});
                std::sort(order.begin(), order.end(), [&](Index a, Index b) {
                    return p.id[static_cast<std::size_t>(a)] < p.id[static_cast<std::size_t>(b)];
                });
                p.reorder(order);
            }
            begin = prepareStart(run, *processor, flow, whole, start, out, options);
            ghostWidth = interactionRange(flow.granular, begin.capillary, p.radius.maxCoeff()) + begin.rc.skin;
            std::ostringstream quiet;
            cut = readDecomposition(run, flow.box, p, ghostWidth, quiet);
            // An open direction's cut is where decomposeCase put it (the grains' extent then).
            caseio::Dictionary const place = caseio::CaseDirectory(processorDir(run, 0)).constantDict("decomposition");
            Eigen::Vector3d const lower = place.vector("lower"), upper = place.vector("upper");
            for (int a = 0; a < 2; ++a) {
                if (!((a == 0 ? flow.box.periodX : flow.box.periodY) > 0.0)) {
                    cut.lower[static_cast<std::size_t>(a)] = lower[a];
                    cut.width[static_cast<std::size_t>(a)] = upper[a] - lower[a];
                }
            }
            // Each rank's grains where the cut puts them (within the half skin they may have moved
            // since the list build before they were written).
            for (Index i = 0; i < local.particles.size(); ++i) {
                Eigen::Vector3d const x = flow.box.wrap(local.particles.position.col(i));
                if (cut.of(x) == rank) continue;
                auto const near = cut.within(x, flow.box, 0.5 * begin.rc.skin);
                if (std::find(near.begin(), near.end(), rank) != near.end()) continue;
                std::ostringstream s;
                s << processorDir(run, rank).string() << "/" << start.name << "/particles.vtp: grain "
                  << local.particles.id[static_cast<std::size_t>(i)] << " at (" << x.transpose() << ") lies outside subdomain "
                  << rank << " of system/decomposeParDict (in subdomain " << cut.of(x)
                  << "): the processor folders were cut otherwise; decompose the case again (decomposeCase -force)";
                throw InputError(s.str());
            }
            out << "Decomposed into " << ranks << " subdomains (" << cut.n[0] << " x " << cut.n[1]
                << "), ghosts within " << ghostWidth << " m of each\n";
            if (root) {
                fs::path const energyFile = run.root() / "postProcessing" / "energy" / "energy.dat";
                for (fs::path const& output : {energyFile, run.root() / "particles.pvd", run.root() / "contacts.pvd"}) {
                    caseio::requireWritablePlace(run.root(), output);
                }
                caseio::requireWritablePlace(run.root(), run.root() / "parallel" / "0");
            }
        });
        // This rank's grains, with the start's masses and clock (and velocities where perturbed).
        {
            auto& p = local.particles;
            p.setDensity(flow.granular.density);
            if (options.perturb > 0) {
                for (Index i = 0; i < p.size(); ++i) {
                    p.velocity.col(i) = whole.particles.velocity.col(whole.particles.indexOf(p.id[static_cast<std::size_t>(i)]));
                }
            }
            local.gravity = whole.gravity;
            local.step = whole.step;
            local.originTime = whole.originTime;
            local.originStep = whole.originStep;
            whole = solver::Scene{};
        }
        double const t0 = begin.t0, dt = flow.control.deltaT;

        std::optional<EnergyFile> energy;
        parallel.agreeOn([&] {
            if (root) {
                energy.emplace(run.root() / "postProcessing" / "energy" / "energy.dat", t0);
                updateCollections(run);
            }
        });
        std::unique_ptr<solver::Domain> domain;
        TimeFolderWriter writer(*processor, flow.control);
        solver::Observers observers;
        ParticleArrays ownGrains;
        Eigen::Matrix3Xd ownForce;
        ContactArrays ownPairs;
        observers.write = [&](solver::Frame const& f) {
            try {
                writer(ownPart(f, ownGrains, ownForce, ownPairs));
            } catch (std::exception const& e) {
                err << "wetFlowSolver: error: " << processor->root().string() << ": " << e.what()
                    << " (rank " << rank << "; every rank stops)\n" << std::flush;
                parallel.abort(caseio::exitInputError);
            }
            parallel.barrier();  // every piece in place
            if (!root) return;
            try {
                std::string const name = writer.lastWritten();
                fs::path const folder = run.root() / "parallel" / name;
                fs::create_directories(folder);
                for (std::string const file : {"particles", "contacts"}) {
                    std::vector<std::string> pieces;
                    for (int k = 0; k < ranks; ++k) {
                        pieces.push_back("../../processor" + std::to_string(k) + "/" + name + "/" + file + ".vtp");
                    }
                    vtkio::writePieces(folder / (file + ".pvtp"), processorDir(run, 0) / name / (file + ".vtp"), pieces);
                }
                updateCollections(run);
            } catch (std::exception const& e) {
                err << "wetFlowSolver: error: " << e.what() << " (every rank stops)\n" << std::flush;
                parallel.abort(caseio::exitInputError);
            }
            log << "Wrote time folder " << writer.lastWritten() << " of processor0 ... processor" << ranks - 1 << "\n"
                << std::flush;
        };
        observers.energy = [&](solver::EnergySample const& e) {
            if (energy) energy->append(e);
        };
        observers.progress = root ? progressLine(log) : [](solver::Progress const&) {};
        bool sampleAtStart = false;
        {
            auto const flags = parallel.allGather(energy && energy->empty() ? "1" : "0");
            sampleAtStart = flags[0] == "1";
        }
        try {
            // Ghosts within the interaction range plus the skin; neighbours within two more skins,
            // as far as a grain and its pair partner move apart between two builds.
            domain = parallel.domain(cut, flow.box, ghostWidth, ghostWidth + 2.0 * begin.rc.skin);
            withContactLaw(flow.granular, begin.capillary, [&](auto const& law) {
                using Law = std::decay_t<decltype(law)>;
                solver::TimeLoop<Law> loop(law, begin.rc, local, *domain);
                loop.setThreads(flow.control.threads);
                loop.sortGrainsInSpace(flow.control.sortGrains);
                loop.run(observers, sampleAtStart);
                if (root) {
                    Index ghosts = 0;
                    for (auto const f : local.particles.fixed) ghosts += solver::isGhost(f) ? 1 : 0;
                    out << "Rank 0: ";
                    logPhaseTimes(loop.phaseTimes(), loop.neighbours().buildCount(), loop.neighbours().pairCount(), out);
                    out << " (" << local.particles.size() - ghosts << " own grains, " << ghosts << " ghosts)\n";
                }
            });
        } catch (solver::NumericalFailure const& failure) {
            if (*failure.what() != '\0') {
                err << "wetFlowSolver: " << failure.what() << ". The last good time folder is "
                    << (writer.lastWritten().empty() ? start.name : writer.lastWritten())
                    << " (processor*/); no partial time folder was left.\n";
            }
            return caseio::exitNumericalFailure;
        } catch (std::exception const& e) {
            err << "wetFlowSolver: error (rank " << rank << "): " << e.what() << " (every rank stops)\n" << std::flush;
            parallel.abort(caseio::exitFatalError);
        }
        out << "End: reached t = " << local.timeAt(local.step, dt) << " s (endTime " << flow.control.endTime << " s, step "
            << local.step << "); last time folder " << writer.lastWritten() << " of processor0 ... processor" << ranks - 1
            << "\n";
        return 0;
    } catch (PeerFailure const&) {
        return caseio::exitInputError;
    }
}

}  // namespace

int runFlowSolver(caseio::CaseDirectory const& run, std::ostream& log, std::ostream& err, FlowRunOptions const& options) {
    if (options.parallel != nullptr) return runFlowSolverParallel(run, log, err, options, *options.parallel);
    run.removeStaleTemporaries();
    FlowCase const flow = readFlowCase(run, log);
    ControlSettings const& control = flow.control;
    caseio::TimeFolder const start = chooseStart(run.times(), control, run.root());
    log << "Starting from time folder " << start.name << "\n";
    solver::Scene scene = readScene(start, flow.box, log);
    FlowStart const begin = prepareStart(run, run, flow, scene, start, log, options);
    double const t0 = begin.t0, dt = control.deltaT;
    solver::RunControl const& rc = begin.rc;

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
    observers.progress = progressLine(log);

    try {
        withContactLaw(flow.granular, begin.capillary, [&](auto const& law) {
            using Law = std::decay_t<decltype(law)>;
            solver::TimeLoop<Law> loop(law, rc, scene);
            loop.setThreads(control.threads);
            loop.sortGrainsInSpace(control.sortGrains);
            loop.run(observers, energy.empty());
            logPhaseTimes(loop.phaseTimes(), loop.neighbours().buildCount(), loop.neighbours().pairCount(), log);
            log << "\n";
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
