// A dry and a wet scene of a few hundred grains on a base of fixed grains in a periodic box,
// tilted to 25 deg (the paper's middle angle), run for a few thousand steps through
// TimeLoop::run: the loop keeps every grain, never fails, the grains stay above the base, the
// kinetic energy grows from rest, and only the wet law makes liquid bridges. And steps joined
// (TimeLoop::advanceSteps, run) give the bits of single steps.

#include "dem/contact/Laws.hpp"
#include "dem/contact/PaperLaw.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <utility>
#include <vector>

namespace {

using namespace dem;

// Table 1 of the paper (docs/physics.md 1) and the defaults of docs/physics.md "Decisions".
constexpr double kn = 1e6, kt = 8e5, gammaN = 0.5, gammaT = 0.5, mu = 0.4, rho = 2600.0, dt = 1.2e-7;
constexpr double meanDiameter = 1.0667e-3;
constexpr double alpha = 25.0;  // [deg], docs/physics.md 1

constexpr int baseCells = 8;          // 8 x 8 fixed grains
constexpr double baseRadius = 0.8e-3; // 1.6 mm base grains
// Base grid spacing: narrow enough that no 0.4 mm grain passes between four base grains
// (pocket half-diagonal 1.167 mm < 0.8 + 0.4 mm), wide enough that grains of neighbouring
// columns (radii <= 0.8 mm, jitter 0.01 mm) never overlap.
constexpr double spacing = 1.65e-3;
constexpr int layers = 5;             // mobile grains per column

using contact::paperLaw;  // the paper's law (libs/contact PaperLaw.hpp)

/// A fixed monolayer of 1.6 mm grains on a grid at z = 0, and above each base grain a column of
/// mobile grains with radii uniform in [0.4, 0.8] mm, each resting on the one below at a gap of
/// +-10 nm with 0.01 mm of horizontal jitter: a loose lattice that starts touching (so that
/// bridges form in the wet scene) and at rest.
solver::Scene chuteScene(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(0.4e-3, 0.8e-3), side(-0.01e-3, 0.01e-3), gap(-1e-8, 1e-8);
    int const columns = baseCells * baseCells;
    solver::Scene scene;
    scene.box.periodX = scene.box.periodY = baseCells * spacing;
    scene.gravity = boundary::Gravity::inclined(9.81, alpha);
    auto& p = scene.particles;
    p.resize(columns * (layers + 1));
    Index i = 0;
    for (int cx = 0; cx < baseCells; ++cx) {
        for (int cy = 0; cy < baseCells; ++cy) {
            Eigen::Vector3d below((cx + 0.5) * spacing, (cy + 0.5) * spacing, 0.0);
            double belowRadius = baseRadius;
            p.position.col(i) = below;
            p.radius[i] = baseRadius;
            p.fixed[static_cast<std::size_t>(i)] = 1;
            ++i;
            for (int k = 0; k < layers; ++k, ++i) {
                double const r = radius(rng);
                double const dx = side(rng), dy = side(rng);
                double const contact = belowRadius + r + gap(rng);
                Eigen::Vector3d const centre = below + Eigen::Vector3d(dx, dy, std::sqrt(contact * contact - dx * dx - dy * dy));
                p.position.col(i) = centre;
                p.radius[i] = r;
                below = centre;
                belowRadius = r;
            }
        }
    }
    for (Index k = 0; k < p.size(); ++k) p.id[static_cast<std::size_t>(k)] = 10 + 3 * k;
    p.setDensity(rho);
    return scene;
}

/// The run's control: the paper's dt, `steps` steps, Verlet skin `skin` [m].
solver::RunControl chuteControl(Index steps, double skin) {
    solver::RunControl control;
    control.deltaT = dt;
    control.endStep = steps;
    control.skin = skin;
    return control;
}

/// Every mobile grain set moving at up to 0.1 m/s per component (uniform, seeded): the list is
/// rebuilt within a short run.
void shake(solver::Scene& scene, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    auto& p = scene.particles;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] == 0) p.velocity.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
}

struct Outcome {
    std::vector<double> kinetic;   ///< translational KE samples [J]
    std::size_t fewestBridges = 0; ///< over the samples after the first
    std::size_t mostBridges = 0;
    std::size_t contacts = 0;      ///< at the end
    long long rebuilds = 0;
};

template <class Law>
Outcome runChute(solver::Scene& scene, Index steps) {
    solver::RunControl control = chuteControl(steps, 0.05e-3);  // skin: docs/physics.md 7.3 item 4
    control.energyEvery = steps / 10;
    Outcome out;
    out.fewestBridges = ~std::size_t{0};
    solver::TimeLoop<Law> loop(paperLaw<Law>(), control, scene);
    solver::Observers observers;
    observers.energy = [&](solver::EnergySample const& e) {
        out.kinetic.push_back(e.kineticEnergy);
        if (e.step > 0) {
            out.fewestBridges = std::min(out.fewestBridges, e.bridges);
            out.mostBridges = std::max(out.mostBridges, e.bridges);
        }
    };
    EXPECT_NO_THROW(loop.run(observers, true));
    out.contacts = loop.neighbours().contactCount();
    out.rebuilds = loop.neighbours().buildCount();
    EXPECT_EQ(scene.step, steps);
    return out;
}

template <class Law>
void checkChute(char const* name, bool wet) {
    solver::Scene scene = chuteScene(wet ? 17u : 18u);
    auto const& p = scene.particles;
    auto const idsBefore = p.id;
    Index const grains = p.size(), mobile = p.mobileCount();
    ASSERT_EQ(mobile, baseCells * baseCells * layers);
    Eigen::Matrix3Xd const basePositions = p.position;

    Index const steps = 5000;
    auto const out = runChute<Law>(scene, steps);

    // Every grain kept, with its id, and the base unmoved.
    ASSERT_EQ(p.size(), grains) << name;
    EXPECT_EQ(p.mobileCount(), mobile) << name;
    auto sortedBefore = idsBefore, sortedAfter = p.id;
    std::sort(sortedBefore.begin(), sortedBefore.end());
    std::sort(sortedAfter.begin(), sortedAfter.end());
    EXPECT_EQ(sortedAfter, sortedBefore) << name;
    double lowest = 1.0, fastest = 0.0;
    for (Index i = 0; i < p.size(); ++i) {
        ASSERT_TRUE(p.position.col(i).allFinite() && p.velocity.col(i).allFinite()) << name;
        if (p.fixed[static_cast<std::size_t>(i)] != 0) {
            EXPECT_EQ(p.position.col(i), basePositions.col(p.indexOf(p.id[static_cast<std::size_t>(i)]))) << name;
            EXPECT_EQ(p.velocity.col(i).norm(), 0.0);
            continue;
        }
        lowest = std::min(lowest, p.position(2, i));
        fastest = std::max(fastest, p.velocity.col(i).norm());
    }
    // Above the base: the lowest a mobile centre can sit is in a pocket of four base grains, 0.28 mm
    // above their centres for a 0.4 mm grain; here the bottom grains rest on top of a base grain.
    EXPECT_GT(lowest, baseRadius) << name;

    // Kinetic energy from rest: zero at the start, then growing as the columns start to move.
    ASSERT_GE(out.kinetic.size(), 3u);
    std::printf("[ measured ] %s: KE samples", name);
    for (double e : out.kinetic) std::printf(" %.3e", e);
    std::printf(" J; fastest %.3e m/s; contacts %zu; bridges %zu..%zu; list builds %lld\n", fastest, out.contacts,
                out.fewestBridges, out.mostBridges, out.rebuilds);
    EXPECT_EQ(out.kinetic.front(), 0.0) << name;
    EXPECT_GT(out.kinetic.back(), 0.0) << name;
    EXPECT_GT(out.kinetic.back(), out.kinetic[out.kinetic.size() / 2]) << name << ": still growing";
    EXPECT_GT(out.contacts, static_cast<std::size_t>(mobile / 2)) << name;
    if (wet) {
        EXPECT_GT(out.fewestBridges, 0u) << name;
    } else {
        EXPECT_EQ(out.mostBridges, 0u) << name;
    }
}

/// The grains and the pair history of two runs, bit for bit.
void expectSameRun(solver::Scene const& a, solver::Scene const& b, neighbour::VerletList const& la, neighbour::VerletList const& lb,
                   char const* what) {
    EXPECT_EQ(a.step, b.step) << what;
    EXPECT_EQ(a.particles.id, b.particles.id) << what;
    EXPECT_EQ(a.particles.position, b.particles.position) << what;
    EXPECT_EQ(a.particles.velocity, b.particles.velocity) << what;
    EXPECT_EQ(a.particles.angularVelocity, b.particles.angularVelocity) << what;
    EXPECT_EQ(a.particles.force, b.particles.force) << what;
    EXPECT_EQ(a.particles.torque, b.particles.torque) << what;
    ASSERT_EQ(la.pairCount(), lb.pairCount()) << what;
    EXPECT_EQ(la.neighbours(), lb.neighbours()) << what;
    for (std::size_t k = 0; k < la.pairCount(); ++k) {
        auto const &s = la.states()[k], &t = lb.states()[k];
        ASSERT_TRUE(s.tangentialSpring == t.tangentialSpring && s.bridge == t.bridge && s.contact == t.contact) << what << ": pair " << k;
    }
}

/// advanceSteps (each step's end left to the next step's first pass) and run (the same, but for
/// the steps the observers look at) against one advance() per step: the same bits, on one thread
/// and on two blocks, with list rebuilds and the grains sorted in space at each.
template <class Law>
void checkStepsJoined(char const* name, bool wet) {
    // Both damping velocities: the lagged ones are the grains' own, which the integration behind
    // the pair loop changes while the loop still reads those of later grains.
    for (auto [threads, damping] : {std::pair{1, integrate::DampingVelocity::predicted}, std::pair{2, integrate::DampingVelocity::predicted},
                                    std::pair{1, integrate::DampingVelocity::lagged}, std::pair{2, integrate::DampingVelocity::lagged}}) {
        solver::RunControl control = chuteControl(2000, 0.02e-3);
        control.dampingVelocity = damping;
        control.energyEvery = 600;  // observed steps between joined ones
        control.checkEvery = 500;
        solver::Scene single = chuteScene(wet ? 21u : 22u);
        shake(single, 5);  // the list rebuilt (and the grains sorted) within the run
        solver::Scene joined = single, observed = single;
        auto const make = [&](solver::Scene& s) {
            auto loop = std::make_unique<solver::TimeLoop<Law>>(paperLaw<Law>(), control, s);
            loop->sortGrainsInSpace(true);
            loop->setThreads(threads);
            return loop;
        };
        auto a = make(single), b = make(joined), c = make(observed);
        for (Index k = 0; k < control.endStep; ++k) a->advance();
        b->advanceSteps(control.endStep);
        std::vector<Index> energySteps;
        solver::Observers observers;
        observers.energy = [&](solver::EnergySample const& e) { energySteps.push_back(e.step); };
        c->run(observers);
        EXPECT_GT(a->neighbours().buildCount(), 2) << name;
        EXPECT_EQ(a->neighbours().threadCount(), threads) << name;
        expectSameRun(single, joined, a->neighbours(), b->neighbours(), name);
        expectSameRun(single, observed, a->neighbours(), c->neighbours(), name);
        EXPECT_EQ(energySteps, (std::vector<Index>{600, 1200, 1800})) << name;
        if (wet) {
            EXPECT_GT(a->neighbours().bridgeCount(), 0u) << name;
        }
    }
}

TEST(ChuteStart, JoinedStepsGiveTheBitsOfSingleStepsDry) { checkStepsJoined<contact::DryContact>("dry", false); }

TEST(ChuteStart, JoinedStepsGiveTheBitsOfSingleStepsWet) { checkStepsJoined<contact::WetContact>("wet", true); }

TEST(ChuteStart, TheListIsRebuiltJustWhenAGrainHasMovedHalfTheSkin) {
    // Step by step, against the positions at the last build: a rebuild exactly at the steps
    // where the largest displacement (by brute force) first exceeds skin/2, as the first pass of
    // each step measures it (VelocityVerlet::beginStep, in each block) for the time loop.
    solver::RunControl const control = chuteControl(3000, 0.01e-3);
    solver::Scene scene = chuteScene(23u);
    shake(scene, 6);
    auto const& p = scene.particles;
    solver::TimeLoop<contact::DryContact> loop(paperLaw<contact::DryContact>(), control, scene);
    loop.advance();  // the first step rebuilds in any case
    int rebuilds = 0;
    double closest = 1.0;  // the nearest any step without a rebuild came to the limit, as a share of it
    double const limit = 0.5 * control.skin;
    while (scene.step < control.endStep) {
        Eigen::Matrix3Xd const reference = loop.neighbours().referencePositions();
        long long const builds = loop.neighbours().buildCount();
        loop.advance();
        double largest = 0.0;
        for (Index i = 0; i < p.size(); ++i) largest = std::max(largest, scene.box.minimumImage(p.position.col(i) - reference.col(i)).norm());
        if (loop.neighbours().buildCount() > builds) {
            ++rebuilds;
            EXPECT_GT(largest, limit) << "step " << scene.step;
        } else {
            EXPECT_LE(largest, limit) << "step " << scene.step;
            closest = std::min(closest, 1.0 - largest / limit);
        }
    }
    EXPECT_GE(rebuilds, 4);
    EXPECT_LT(closest, 0.01);  // steps just short of the limit were tested
}

TEST(ChuteStart, ADryRunFromAWetHistoryKeepsItsSpringsAndNoBridges) {
    // A wet run's pair history (springs and bridges) seeds a dry run of the same grains: the
    // springs carry over, the bridges do not (the dry law has none), from the first step on.
    solver::RunControl const control = chuteControl(500, 0.05e-3);
    solver::Scene scene = chuteScene(24u);
    solver::TimeLoop<contact::WetContact> wet(paperLaw<contact::WetContact>(), control, scene);
    wet.advanceSteps(control.endStep);
    scene.history = pairloop::activePairs(wet.neighbours(), scene.particles, nullptr);
    std::size_t const contacts = wet.neighbours().contactCount();
    ASSERT_GT(wet.neighbours().bridgeCount(), contacts / 2);
    scene.hasForces = false;
    solver::TimeLoop<contact::DryContact> dry(paperLaw<contact::DryContact>(), control, scene);
    EXPECT_EQ(dry.neighbours().bridgeCount(), 0u);
    EXPECT_EQ(dry.neighbours().contactCount(), contacts);
    dry.advance();
    EXPECT_EQ(dry.neighbours().bridgeCount(), 0u);
    EXPECT_EQ(dry.energySample().bridges, 0u);
}

TEST(ChuteStart, DryScene) {
    static_assert(!contact::DryContact::hasCohesion, "the dry run's law has no bridges");
    checkChute<contact::DryContact>("dry", false);
}

TEST(ChuteStart, WetScene) {
    static_assert(contact::WetContact::hasCohesion && contact::WetContact::hasViscous);
    checkChute<contact::WetContact>("wet", true);
}

}  // namespace
