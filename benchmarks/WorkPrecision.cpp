// Run time against error (docs/physics.md 6b): the head-on damped binary collisions (small-small,
// small-large, large-large pairs, 40 onset phases each, error against the exact restitution of
// the force-clamped spring-dashpot: mean and largest |e - e_exact|, and the signed mean bias) and a small flowing chute (wet, from one developed state,
// error of the mean kinetic energy per grain over a fixed physical time against a dt0/16
// reference), at dt0, dt0/2, dt0/4, dt0/8, with the predicted and with the lagged dashpot
// velocity. Cost: wall seconds per simulated second (collisions: steps per collision). Writes
// workPrecision.dat (a table) to --out and prints it; etc/benchmark/workPrecision plots it.
//
//   workPrecision [--out DIR] [--flow-steps N] [--mobile N]

#include "ChuteScene.hpp"

#include "dem/contact/CollisionTime.hpp"
#include "dem/contact/Laws.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace dem;
using Clock = std::chrono::steady_clock;

struct CollisionError {
    double bias = 0.0;  ///< mean of e - e_exact over the phases (docs/physics.md 4.1's "mean bias")
    double mean = 0.0, max = 0.0, steps = 0.0;
};

/// 40 head-on collisions at 0.1 m/s, the contact starting at 40 phases within a step.
CollisionError collisions(double ri, double rj, double dt, integrate::DampingVelocity damping) {
    auto const law = bench::paperLaw<contact::DryContact>();
    double const mi = bench::rho * 4.0 / 3.0 * M_PI * ri * ri * ri, mj = bench::rho * 4.0 / 3.0 * M_PI * rj * rj * rj;
    double const exact = contact::LinearCollision::of(bench::kn, bench::gammaN, mi * mj / (mi + mj)).restitutionClamped;
    double const v0 = 0.1;
    CollisionError e;
    int const phases = 40;
    for (int k = 0; k < phases; ++k) {
        solver::Scene s;
        auto& p = s.particles;
        p.resize(2);
        double const gap = (5.0 + (k + 0.5) / phases) * v0 * dt;  // contact after 5.x steps
        p.position.col(0) = Eigen::Vector3d(0.0, 0.0, 0.0);
        p.position.col(1) = Eigen::Vector3d(ri + rj + gap, 0.0, 0.0);
        p.radius << ri, rj;
        p.velocity.col(0) = Eigen::Vector3d(0.5 * v0, 0.0, 0.0);
        p.velocity.col(1) = Eigen::Vector3d(-0.5 * v0, 0.0, 0.0);
        p.id = {1, 2};
        p.setDensity(bench::rho);
        solver::RunControl c;
        c.deltaT = dt;
        c.skin = 0.05e-3;
        c.endStep = 1 << 30;
        c.dampingVelocity = damping;
        c.maxOverlapRatio = 1.0;
        solver::TimeLoop<contact::DryContact> loop(law, c, s);
        bool touched = false;
        Index steps = 0;
        for (;;) {
            loop.advance();
            ++steps;
            bool const inContact = loop.neighbours().contactCount() > 0;
            touched = touched || inContact;
            if (touched && !inContact) break;
            if (steps > 100000) break;
        }
        double const after = (p.velocity(0, 1) - p.velocity(0, 0)) / v0;  // e = separation speed / approach speed
        double const err = std::abs(after - exact);
        e.bias += (after - exact) / phases;
        e.mean += err / phases;
        e.max = std::max(e.max, err);
        e.steps += static_cast<double>(steps) / phases;
    }
    return e;
}

struct FlowResult {
    double meanKE = 0.0;         ///< translational KE per mobile grain, time average over the run [J]
    double wallPerSimSecond = 0.0;
};

FlowResult flow(solver::Scene const& start, double dt, Index steps, integrate::DampingVelocity damping) {
    solver::Scene s = start;
    solver::RunControl c;
    c.deltaT = dt;
    c.skin = bench::skin;
    c.endStep = s.step + steps;
    c.dampingVelocity = damping;
    solver::TimeLoop<contact::WetContact> loop(bench::paperLaw<contact::WetContact>(), c, s);
    loop.sortGrainsInSpace(true);
    double const mobile = static_cast<double>(s.particles.mobileCount());
    double sum = 0.0;
    Index samples = 0;
    Index const every = std::max<Index>(1, steps / 200);
    auto const t0 = Clock::now();
    for (Index k = 1; k <= steps; ++k) {
        loop.advance();
        if (k % every == 0) {
            sum += loop.energySample().kineticEnergy / mobile;
            ++samples;
        }
    }
    double const wall = std::chrono::duration<double>(Clock::now() - t0).count();
    return {sum / static_cast<double>(samples), wall / (static_cast<double>(steps) * dt)};
}

}  // namespace

int main(int argc, char** argv) {
    std::string out = ".";
    Index flowSteps = 4000;  // at dt0: 0.48 ms of flow
    Index mobile = 2000;
    for (int a = 1; a + 1 < argc; a += 2) {
        std::string const arg = argv[a];
        if (arg == "--out") out = argv[a + 1];
        else if (arg == "--flow-steps") flowSteps = std::stoll(argv[a + 1]);
        else if (arg == "--mobile") mobile = std::stoll(argv[a + 1]);
    }
    std::filesystem::create_directories(out);
    std::FILE* table = std::fopen((std::filesystem::path(out) / "workPrecision.dat").c_str(), "w");
    auto both = [&](char const* fmt, auto... v) {
        std::printf(fmt, v...);
        std::fprintf(table, fmt, v...);
    };
    both("# Work-precision study (docs/physics.md 6b); dt0 = %.3g s. Collisions: |e - e_exact| over 40 onset phases,\n"
         "# e_exact the force-clamped restitution. Flow: wet chute, %lld mobile grains, %.3g s of flow from one\n"
         "# developed state, time-averaged KE per grain against the dt0/16 run (same damping mode).\n",
         bench::dt, static_cast<long long>(mobile), static_cast<double>(flowSteps) * bench::dt);
    both("# damping divisor dt ss_mean ss_max sl_mean sl_max ll_mean ll_max ss_steps flow_relErr flow_wall_per_sim_s"
         " ss_bias sl_bias ll_bias\n");

    bench::ChuteSpec spec;
    spec.mobile = mobile;
    spec.baseCells = 8;
    spec.period = 28.6e-3 * 8.0 / 25.0;
    solver::Scene scene = bench::chuteScene(spec);
    {
        solver::RunControl c;
        c.deltaT = bench::dt;
        c.skin = bench::skin;
        c.endStep = 2000;
        solver::TimeLoop<contact::WetContact> loop(bench::paperLaw<contact::WetContact>(), c, scene);
        while (loop.step() < c.endStep) loop.advance();
        scene.history = pairloop::activePairs(loop.neighbours(), scene.particles, nullptr);
        scene.hasForces = false;
        scene.step = 0;
        scene.originStep = 0;
    }
    for (auto damping : {integrate::DampingVelocity::predicted, integrate::DampingVelocity::lagged}) {
        char const* name = damping == integrate::DampingVelocity::predicted ? "predicted" : "lagged";
        double const reference = flow(scene, bench::dt / 16.0, flowSteps * 16, damping).meanKE;
        for (int divisor : {1, 2, 4, 8}) {
            double const dt = bench::dt / divisor;
            auto const ss = collisions(0.4e-3, 0.4e-3, dt, damping);
            auto const sl = collisions(0.4e-3, 0.8e-3, dt, damping);
            auto const ll = collisions(0.8e-3, 0.8e-3, dt, damping);
            auto const f = flow(scene, dt, flowSteps * divisor, damping);
            both("%s %d %.4g %.3e %.3e %.3e %.3e %.3e %.3e %.1f %.3e %.4g %.3e %.3e %.3e\n", name, divisor, dt, ss.mean, ss.max,
                 sl.mean, sl.max, ll.mean, ll.max, ss.steps, std::abs(f.meanKE - reference) / reference, f.wallPerSimSecond,
                 ss.bias, sl.bias, ll.bias);
            std::fflush(table);
        }
        both("\n\n");
    }
    std::fclose(table);
    return 0;
}
