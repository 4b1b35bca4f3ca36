// Micro-benchmarks (Google Benchmark) of the step's kernels on a developed chute of 4,000 mobile
// grains (ChuteScene.hpp), or on a case's state (DEM_BENCH_DRY_CASE, DEM_BENCH_WET_CASE): the dry and the wet pair kernel, the neighbour rebuild (as given and sorted in space), the
// integrator (two passes, or one between joined steps), one whole step and 16 joined ones. Items per second are listed pairs (kernels, rebuild) or grains
// (integrator, step). Not a test: run by hand, e.g.
//   build/benchmarks/microBenchmarks --benchmark_repetitions=5 --benchmark_report_aggregates_only

#include "CaseScene.hpp"
#include "ChuteScene.hpp"

#include "dem/contact/Laws.hpp"
#include "dem/pairloop/PairLoop.hpp"
#include "dem/simd/GatherOps.hpp"
#include "dem/solver/TimeLoop.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <random>

namespace {

using namespace dem;

/// A chute developed for 1000 steps under `Law`, with its pair history in scene.history; or,
/// where DEM_BENCH_DRY_CASE (DEM_BENCH_WET_CASE for a wet law) names a case, that case's latest
/// state (etc/benchmark/makeFlowStates: the paper's full-size flow).
template <class Law>
solver::Scene const& developed() {
    static solver::Scene const scene = [] {
        if (char const* dir = std::getenv(Law::hasCohesion ? "DEM_BENCH_WET_CASE" : "DEM_BENCH_DRY_CASE")) {
            solver::Scene s = bench::caseScene(dir);
            s.hasForces = false;
            return s;
        }
        bench::ChuteSpec spec;
        spec.mobile = 4000;
        spec.baseCells = 12;
        spec.period = 28.6e-3 * 12.0 / 25.0;
        solver::Scene s = bench::chuteScene(spec);
        solver::RunControl c;
        c.deltaT = bench::dt;
        c.skin = bench::skin;
        c.endStep = 1000;
        solver::TimeLoop<Law> loop(bench::paperLaw<Law>(), c, s);
        while (loop.step() < c.endStep) loop.advance();
        s.history = pairloop::activePairs(loop.neighbours(), s.particles, nullptr);
        s.hasForces = false;
        return s;
    }();
    return scene;
}

template <class Law>
void pairKernel(benchmark::State& state) {
    solver::Scene s = developed<Law>();
    Law const law = bench::paperLaw<Law>();
    neighbour::VerletList list(law.reach(), bench::skin);
    list.seedHistory(s.history);
    list.build(s.particles, s.box);
    auto& p = s.particles;
    Eigen::Matrix3Xd const v = p.velocity, w = p.angularVelocity;
    for (auto _ : state) {
        p.clearForces();
        auto stats = pairloop::computePairForces(law, list, p, s.box, v, w, bench::dt);
        benchmark::DoNotOptimize(stats);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(list.pairCount()));
    state.counters["pairs/grain"] = static_cast<double>(list.pairCount()) / static_cast<double>(p.mobileCount());
    state.counters["contacts"] = static_cast<double>(list.contactCount());
}

void rebuild(benchmark::State& state) {
    solver::Scene s = developed<contact::WetContact>();
    auto const law = bench::paperLaw<contact::WetContact>();
    neighbour::VerletList list(law.reach(), bench::skin);
    list.seedHistory(s.history);
    list.build(s.particles, s.box);
    for (auto _ : state) {
        list.build(s.particles, s.box);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(list.pairCount()));
}

/// The rebuild of the time loop (sortGrainsInSpace): grains sorted by cell, then listed.
void sortedRebuild(benchmark::State& state) {
    solver::Scene s = developed<contact::WetContact>();
    auto const law = bench::paperLaw<contact::WetContact>();
    neighbour::VerletList list(law.reach(), bench::skin);
    list.seedHistory(s.history);
    std::vector<Index> order;
    list.sortAndBuild(s.particles, s.box, order);
    for (auto _ : state) {
        list.sortAndBuild(s.particles, s.box, order);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long long>(list.pairCount()));
}

/// The developed dry chute with test forces and torques on its grains, for the integrator's passes.
solver::Scene loadedChute() {
    solver::Scene s = developed<contact::DryContact>();
    s.particles.force.setRandom();
    s.particles.torque.setRandom();
    s.particles.force *= 1e-6;
    s.particles.torque *= 1e-12;
    return s;
}

void integrator(benchmark::State& state) {
    solver::Scene s = loadedChute();
    auto& p = s.particles;
    integrate::VelocityVerlet vv;
    Eigen::Matrix3Xd v, w;
    boundary::Gravity const none{};
    // The passes of the first engine's step: firstHalf, wrap, the damping velocities (copies),
    // cleared accumulators, gravity, secondHalf (the pair forces left out).
    for (auto _ : state) {
        vv.firstHalf(p, 1e-12);
        for (Index i = 0; i < p.size(); ++i) p.position.col(i) = s.box.wrap(p.position.col(i));
        vv.dampingVelocities(p, 1e-12, v, w);
        Eigen::Matrix3Xd const f = p.force, t = p.torque;  // keep the test forces (not part of the step)
        p.clearForces();
        p.force = f;
        p.torque = t;
        none.apply(p);
        vv.secondHalf(p, 1e-12);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * p.size());
}

/// The fused passes the time loop uses (beginStep, endStep), against the separate ones above;
/// `joined`: the one pass of TimeLoop::advanceSteps between steps instead, the last step's end
/// and the next one's first pass grain by grain (beginStep with finishGravity).
template <bool joined>
void integratorFused(benchmark::State& state) {
    solver::Scene s = loadedChute();
    auto& p = s.particles;
    integrate::VelocityVerlet vv;
    Eigen::Matrix3Xd v(3, p.size()), w(3, p.size());
    Eigen::Vector3d const g(0.0, 0.0, 0.0);
    for (auto _ : state) {
        Eigen::Matrix3Xd const f = p.force, t = p.torque;  // as above
        vv.beginStep(p, 1e-12, s.box, v, w, 0, -1, nullptr, joined ? &g : nullptr);
        p.force = f;
        p.torque = t;
        if (!joined) vv.endStep(p, 1e-12, g);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * p.size());
}

/// One whole step per iteration (advance()), or with `steps` > 1 that many at a time
/// (TimeLoop::advanceSteps, as wetFlowSolver runs between its observations: each step's end
/// joins the next step's first pass).
template <class Law, Index steps = 1>
void wholeStep(benchmark::State& state) {
    solver::Scene s = developed<Law>();
    solver::RunControl c;
    c.deltaT = bench::dt;
    c.skin = bench::skin;
    c.endStep = 1 << 30;
    solver::TimeLoop<Law> loop(bench::paperLaw<Law>(), c, s);
    loop.sortGrainsInSpace(true);
    for (auto _ : state) {
        if constexpr (steps == 1) loop.advance();
        else loop.advanceSteps(steps);
    }
    state.SetItemsProcessed(state.iterations() * steps * s.particles.mobileCount());
}

#ifdef DEM_PAIR_SCAN_ROWS
/// The grains' positions of a Verlet list's worth of pairs (80,000 partners among 20,000 grains,
/// a few apart as in a sorted list), one lane group at a time: by three gathers per group
/// (`load` false) or by GatherOps::triples' plain loads and shuffles (`load` true), what the
/// pair loop's scan and gathers take of each listed pair and contact (docs/performance.md,
/// "Gathers and loads").
template <bool load>
void positionsOfPartners(benchmark::State& state) {
    using O = simd::GatherOps;
    constexpr int grains = 20000, pairs = 80000;
    std::vector<double> x(3 * grains);
    std::vector<std::int32_t> partner(pairs);
    std::mt19937 random(1);
    for (auto& v : x) v = std::uniform_real_distribution<double>(0.0, 1.0)(random);
    for (int k = 0; k < pairs; ++k) partner[static_cast<std::size_t>(k)] = static_cast<std::int32_t>((k / 4 * 7 + random() % 40) % grains);
    auto const all = O::first(O::width);
    O::D const zero = O::broadcast(0.0);
    for (auto _ : state) {
        O::D sum = zero;
        for (int k = 0; k < pairs; k += O::width) {
            O::I const j = O::indices(partner.data() + k, all);
            O::D r[3];
            if constexpr (load) {
                O::triples(zero, all, j, x.data(), r);
            } else {
                O::I const j3 = O::plus(j, O::plus(j, j));
                for (int d = 0; d < 3; ++d) r[d] = O::gather(zero, all, j3, x.data() + d);
            }
            sum = O::minus(sum, O::minus(O::minus(zero, r[0]), O::minus(r[1], r[2])));
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
#endif

}  // namespace

BENCHMARK(pairKernel<dem::contact::DryContact>)->Name("pairKernel/dry")->Unit(benchmark::kMicrosecond);
BENCHMARK(pairKernel<dem::contact::WetContact>)->Name("pairKernel/wet")->Unit(benchmark::kMicrosecond);
BENCHMARK(rebuild)->Name("neighbourRebuild/wet")->Unit(benchmark::kMicrosecond);
BENCHMARK(sortedRebuild)->Name("neighbourRebuild/wetSorted")->Unit(benchmark::kMicrosecond);
BENCHMARK(integrator)->Name("integrator/separate")->Unit(benchmark::kMicrosecond);
BENCHMARK(integratorFused<false>)->Name("integrator/fused")->Unit(benchmark::kMicrosecond);
BENCHMARK(integratorFused<true>)->Name("integrator/joined")->Unit(benchmark::kMicrosecond);
BENCHMARK(wholeStep<dem::contact::DryContact>)->Name("step/dry")->Unit(benchmark::kMicrosecond);
BENCHMARK(wholeStep<dem::contact::WetContact>)->Name("step/wet")->Unit(benchmark::kMicrosecond);
BENCHMARK(wholeStep<dem::contact::DryContact, 16>)->Name("steps16/dry")->Unit(benchmark::kMicrosecond);
BENCHMARK(wholeStep<dem::contact::WetContact, 16>)->Name("steps16/wet")->Unit(benchmark::kMicrosecond);

#ifdef DEM_PAIR_SCAN_ROWS
BENCHMARK(positionsOfPartners<false>)->Name("partnerPositions/gathers")->Unit(benchmark::kMicrosecond);
BENCHMARK(positionsOfPartners<true>)->Name("partnerPositions/loads")->Unit(benchmark::kMicrosecond);
#endif

BENCHMARK_MAIN();
