// The scene benchmark: the full-size flowing chute (ChuteScene.hpp), dry and wet. It builds the
// scene, lets it develop (--develop steps), snapshots the developed state (grains and pair
// history) and then times --steps steps from that same snapshot --repeat times, printing the
// median and every run. Output: particle-steps per second (mobile grains x steps / wall s), pair
// evaluations per second (listed pairs x steps / wall s), contacts and bridges per grain, memory
// per grain, and the phase split of the median run. Not a test: it is built by CMake and run by
// hand or by etc/benchmark/compareLammps.
//
//   sceneBenchmark [--law dry|wet|both|hertz|rolling] [--steps N] [--develop N] [--repeat N] [--threads N]
//                  [--mobile N] [--write-lammps FILE] [--no-sort] [--lagged]
//                  [--case DIR | --dry-case DIR --wet-case DIR]
// (--case DIR: start from the latest time folder of a wetFlowSolver case instead of the built
// scene, e.g. a real flow made by etc/benchmark/makeFlowStates; --dry-case and --wet-case give
// each law its own case. No development steps are run on a case's state unless --develop is
// given; the pair history of contacts.vtp is kept.)
// (--lagged: the dashpots see v_{n+1/2} instead of the predicted v_{n+1}; --no-sort: grains are
// not sorted in space at rebuilds)

#include "CaseScene.hpp"
#include "ChuteScene.hpp"

#include "dem/contact/Laws.hpp"
#include "dem/contact/rolling/ElasticPlasticRolling.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/pairloop/PairLoop.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using namespace dem;

struct Options {
    std::string law = "both";
    Index steps = 2000;
    Index develop = 3000;
    int repeat = 3;
    int threads = 1;
    Index mobile = 19600;
    bool developGiven = false;
    std::string lammps;
    std::string dryCase, wetCase;
    bool sort = true;
    bool lagged = false;
    double skinFactor = 0.1;  ///< Verlet skin / d_min (wetFlowSolver's `skin`)
};

double peakRssBytes() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) * 1024.0;
}

template <class T>
double bytes(std::vector<T> const& v) {
    return static_cast<double>(v.capacity() * sizeof(T));
}

double bytes(Eigen::Matrix3Xd const& m) { return static_cast<double>(m.size()) * 8.0; }
double bytes(Eigen::VectorXd const& m) { return static_cast<double>(m.size()) * 8.0; }

/// The memory the engine holds for the scene: particle arrays, neighbour list and pair states.
template <class Loop>
double engineBytes(solver::Scene const& s, Loop const& loop) {
    auto const& p = s.particles;
    double b = bytes(p.position) + bytes(p.velocity) + bytes(p.angularVelocity) + bytes(p.force) + bytes(p.torque) +
               bytes(p.radius) + bytes(p.mass) + bytes(p.invMass) + bytes(p.invInertia) + bytes(p.id) + bytes(p.fixed);
    auto const& list = loop.neighbours();
    b += bytes(list.offsets()) + bytes(list.neighbours()) + bytes(list.states());
    b += static_cast<double>(loop.workspaceBytes());
    return b;
}

/// The developed state as a LAMMPS data file (atom_style sphere: id type diameter density x y z,
/// then velocities with the angular velocity), type 2 for the fixed base. LAMMPS ids are 1 .. N in
/// storage order (a case's ids may start at 0, which LAMMPS refuses).
void writeLammpsData(solver::Scene const& s, std::string const& file) {
    auto const& p = s.particles;
    std::ofstream out(file);
    out << std::setprecision(17);
    out << "wetGranular chute benchmark state\n\n" << p.size() << " atoms\n2 atom types\n\n";
    double zlo = 1e300, zhi = -1e300;
    for (Index i = 0; i < p.size(); ++i) {
        zlo = std::min(zlo, p.position(2, i) - p.radius[i]);
        zhi = std::max(zhi, p.position(2, i) + p.radius[i]);
    }
    out << "0 " << s.box.periodX << " xlo xhi\n0 " << s.box.periodY << " ylo yhi\n"
        << zlo - 1e-3 << " " << zhi + 20e-3 << " zlo zhi\n\nAtoms # sphere\n\n";
    for (Index i = 0; i < p.size(); ++i) {
        out << i + 1 << " " << (p.fixed[static_cast<std::size_t>(i)] ? 2 : 1) << " "
            << 2.0 * p.radius[i] << " " << bench::rho << " " << p.position(0, i) << " " << p.position(1, i) << " "
            << p.position(2, i) << "\n";
    }
    out << "\nVelocities\n\n";
    for (Index i = 0; i < p.size(); ++i) {
        out << i + 1 << " " << p.velocity(0, i) << " " << p.velocity(1, i) << " " << p.velocity(2, i)
            << " " << p.angularVelocity(0, i) << " " << p.angularVelocity(1, i) << " " << p.angularVelocity(2, i) << "\n";
    }
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

/// The paper's dry law with rolling resistance (`rollingModel epsd2; rollingFriction 0.1;`).
using RollingContact = contact::ContactLaw<contact::LinearSpringDashpot, contact::CoulombSpringDashpot, contact::NoCohesion,
                                           contact::NoViscous, contact::ElasticPlasticRolling>;

/// The paper's laws, Hertz-Mindlin grains whose normal stiffness at an overlap of 1e-3 of a
/// mean radius is about the paper's k_n (E 7e10 Pa, nu 0.25: glass-like), e 0.5, the paper's mu,
/// or the paper's dry law with a rolling friction of 0.1.
template <class Law>
Law benchmarkLaw() {
    if constexpr (std::is_same_v<Law, contact::HertzMindlinContact>) {
        return contact::hertzMindlinLaw(7e10, 0.25, 0.5, 0.4, 2600.0);
    } else if constexpr (std::is_same_v<Law, RollingContact>) {
        auto const dry = bench::paperLaw<contact::DryContact>();
        return {dry.normal, dry.tangential, {}, {}, {0.1}};
    } else {
        return bench::paperLaw<Law>();
    }
}

template <class Law>
void benchmark(char const* name, Options const& o, std::string const& caseDir) {
    Law const law = benchmarkLaw<Law>();
    bench::ChuteSpec spec;
    spec.mobile = o.mobile;
    solver::Scene scene = caseDir.empty() ? bench::chuteScene(spec) : bench::caseScene(caseDir);
    Index const develop = caseDir.empty() || o.developGiven ? o.develop : 0;
    solver::RunControl control;
    control.deltaT = bench::dt;
    control.skin = o.skinFactor * 2.0 * scene.particles.radius.minCoeff();
    control.endStep = develop;
    if (o.lagged) control.dampingVelocity = integrate::DampingVelocity::lagged;
    // Develop: contacts, bridges and rebuilds of a sheared, agitated pile.
    {
        solver::TimeLoop<Law> loop(law, control, scene);
        while (loop.step() < develop) loop.advance();
        scene.history = pairloop::activePairs(loop.neighbours(), scene.particles, nullptr);
        scene.hasForces = false;
    }
    if (!o.lammps.empty()) writeLammpsData(scene, o.lammps);
    Index const mobile = scene.particles.mobileCount();

    std::vector<double> wall, pairRate, stepRate;
    std::vector<solver::PhaseTimes> phases;
    double memory = 0.0, pairsPerGrain = 0.0, contactsPerGrain = 0.0, bridgesPerGrain = 0.0, rebuilds = 0.0;
    for (int r = 0; r < o.repeat; ++r) {
        solver::Scene run = scene;
        solver::RunControl c = control;
        c.endStep = run.step + o.steps;
        solver::TimeLoop<Law> loop(law, c, run);
        loop.sortGrainsInSpace(o.sort);
        double pairSteps = 0.0;
        auto const t0 = std::chrono::steady_clock::now();
        loop.advanceSteps(o.steps, [&] { pairSteps += static_cast<double>(loop.neighbours().pairCount()); });
        double const seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        wall.push_back(seconds);
        stepRate.push_back(static_cast<double>(mobile) * static_cast<double>(o.steps) / seconds);
        pairRate.push_back(pairSteps / seconds);
        phases.push_back(loop.phaseTimes());
        memory = engineBytes(run, loop) / static_cast<double>(run.particles.size());
        pairsPerGrain = pairSteps / static_cast<double>(o.steps) / static_cast<double>(mobile);
        contactsPerGrain = static_cast<double>(loop.neighbours().contactCount()) / static_cast<double>(mobile);
        bridgesPerGrain = static_cast<double>(loop.neighbours().bridgeCount()) / static_cast<double>(mobile);
        rebuilds = static_cast<double>(loop.neighbours().buildCount());
    }
    auto const order = static_cast<std::size_t>(std::find(wall.begin(), wall.end(), median(wall)) - wall.begin());
    auto const& ph = phases[std::min(order, phases.size() - 1)];
    double phaseSum = 0.0;
    for (double t : ph.seconds) phaseSum += t;
    std::cout << std::setprecision(4);
    std::cout << "law " << name << " threads " << o.threads << " mobile " << mobile << " steps " << o.steps << " repeat "
              << o.repeat << "\n";
    std::cout << "  particle-steps/s median " << median(stepRate) << "  (runs:";
    for (double v : stepRate) std::cout << " " << v;
    std::cout << ")\n  pair evaluations/s median " << median(pairRate) << "\n  wall s median " << median(wall)
              << "\n  listed pairs/grain " << pairsPerGrain << "  contacts/grain " << contactsPerGrain << "  bridges/grain "
              << bridgesPerGrain << "  rebuilds " << rebuilds << " in " << o.steps << " steps\n  memory/grain (engine) "
              << memory << " B  peak RSS/grain " << peakRssBytes() / static_cast<double>(scene.particles.size()) << " B\n  phases:";
    for (std::size_t k = 0; k < ph.seconds.size(); ++k) {
        std::cout << " " << solver::PhaseTimes::names[k] << " " << std::setprecision(3) << 100.0 * ph.seconds[k] / phaseSum << "%";
    }
    std::cout << std::endl;
    std::cout << "RESULT " << name << " " << o.threads << " " << median(stepRate) << " " << median(pairRate) << " " << memory
              << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int a = 1; a < argc; ++a) {
        std::string const arg = argv[a];
        auto next = [&]() -> std::string {
            if (a + 1 >= argc) {
                std::cerr << "sceneBenchmark: " << arg << " needs a value\n";
                std::exit(2);
            }
            return argv[++a];
        };
        if (arg == "--law") o.law = next();
        else if (arg == "--steps") o.steps = std::stoll(next());
        else if (arg == "--develop") {
            o.develop = std::stoll(next());
            o.developGiven = true;
        }
        else if (arg == "--case") o.dryCase = o.wetCase = next();
        else if (arg == "--dry-case") o.dryCase = next();
        else if (arg == "--wet-case") o.wetCase = next();
        else if (arg == "--repeat") o.repeat = std::stoi(next());
        else if (arg == "--threads") o.threads = std::stoi(next());
        else if (arg == "--mobile") o.mobile = std::stoll(next());
        else if (arg == "--write-lammps") o.lammps = next();
        else if (arg == "--no-sort") o.sort = false;
        else if (arg == "--lagged") o.lagged = true;
        else if (arg == "--skin") o.skinFactor = std::stod(next());
        else {
            std::cerr << "usage: sceneBenchmark [--law dry|wet|both|hertz|rolling] [--steps N] [--develop N] [--repeat N] [--threads N]"
                         " [--mobile N] [--write-lammps FILE] [--no-sort] [--lagged] [--skin F (x d_min, default 0.1)]"
                         " [--case DIR | --dry-case DIR --wet-case DIR]\n";
            return 2;
        }
    }
#ifdef _OPENMP
    omp_set_num_threads(o.threads);
#else
    o.threads = 1;
#endif
    if (o.law == "dry" || o.law == "both") benchmark<contact::DryContact>("dry", o, o.dryCase);
    if (o.law == "wet" || o.law == "both") benchmark<contact::WetContact>("wet", o, o.wetCase);
    if (o.law == "hertz") benchmark<contact::HertzMindlinContact>("hertz", o, o.dryCase);
    if (o.law == "rolling") benchmark<RollingContact>("rolling", o, o.dryCase);
    return 0;
}
