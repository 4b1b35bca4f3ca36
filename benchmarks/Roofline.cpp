// The host's limits and the contact laws' work, for the roofline of docs/performance.md: the
// peak of the multiply-add units (independent chains of fused multiply-adds on lanes::Real, the
// build's vector width), the divider's throughput (square roots of lanes), the memory bandwidth
// (a triad over arrays far beyond the caches, and over arrays that fit the L2 cache), and the
// floating-point operations of one contact of the dry and the wet law, counted by running the
// laws' own templated bodies on a number type that counts them. Not a test: run by hand,
//   build/benchmarks/roofline [--repeat N]
// which prints one table (medians of N runs of each measurement).

#include "dem/simd/Lanes.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

// A number that counts the operations done on it, for the laws' templated bodies (T): declared
// before the law headers so that their calls of lanes::select, max, sqrt and rsqrt find it.
namespace dem::lanes {
struct OperationCount {
    long long add = 0, mul = 0, div = 0, sqrt = 0, compare = 0;
    long long flops() const { return add + mul + div + sqrt; }
};
inline OperationCount counted;
struct Counted {
    double v = 0.0;
    Counted() = default;
    Counted(double x) : v(x) {}  // NOLINT: constants mix in as in the laws (T{} + 0.0)
};
inline Counted operator+(Counted a, Counted b) { ++counted.add; return {a.v + b.v}; }
inline Counted operator-(Counted a, Counted b) { ++counted.add; return {a.v - b.v}; }
inline Counted operator*(Counted a, Counted b) { ++counted.mul; return {a.v * b.v}; }
inline Counted operator/(Counted a, Counted b) { ++counted.div; return {a.v / b.v}; }
inline Counted operator-(Counted a) { return {-a.v}; }  // a sign flip, folded into the next operation
inline Counted operator+(Counted a, double b) { return a + Counted(b); }
inline Counted operator+(double a, Counted b) { return Counted(a) + b; }
inline Counted operator-(Counted a, double b) { return a - Counted(b); }
inline Counted operator-(double a, Counted b) { return Counted(a) - b; }
inline Counted operator*(Counted a, double b) { return a * Counted(b); }
inline Counted operator*(double a, Counted b) { return Counted(a) * b; }
inline Counted operator/(Counted a, double b) { return a / Counted(b); }
inline Counted operator/(double a, Counted b) { return Counted(a) / b; }
inline bool operator<(Counted a, Counted b) { ++counted.compare; return a.v < b.v; }
inline bool operator>(Counted a, Counted b) { ++counted.compare; return a.v > b.v; }
inline bool operator<=(Counted a, Counted b) { ++counted.compare; return a.v <= b.v; }
inline bool operator<(Counted a, double b) { return a < Counted(b); }
inline bool operator>(Counted a, double b) { return a > Counted(b); }
inline bool operator<=(Counted a, double b) { return a <= Counted(b); }
inline Counted select(bool m, Counted a, Counted b) { return m ? a : b; }
inline Counted max(Counted a, Counted b) { ++counted.compare; return a.v > b.v ? a : b; }
inline Counted sqrt(Counted a) { ++counted.sqrt; return {std::sqrt(a.v)}; }
inline Counted rsqrt(Counted a) { ++counted.sqrt; ++counted.div; return {1.0 / std::sqrt(a.v)}; }
inline Counted sqrtRatio(Counted a, Counted b) { ++counted.sqrt; ++counted.div; return {std::sqrt(a.v / b.v)}; }
inline Counted exp(Counted a) {
    counted.mul += 16;  // lanes::exp: its reduction and its Taylor polynomial, about 16 multiply-adds
    counted.add += 16;
    return {std::exp(a.v)};
}
}  // namespace dem::lanes

#include "dem/contact/Laws.hpp"

namespace {

using namespace dem;
using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

template <class F>
double medianSeconds(int repeat, F&& f) {
    std::vector<double> t;
    for (int r = 0; r < repeat; ++r) {
        auto const t0 = Clock::now();
        f();
        t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return median(t);
}

/// `chains` independent chains of lanes, each advanced `iterations` times by step (one operation
/// of the units measured), in registers: the chains are locals of the timed body (an empty asm on
/// each made GCC keep the array in memory), and IEEE arithmetic forbids folding the steps.
/// Returns lane-steps per second; `first` + c `spacing` starts chain c.
template <int chains, class Step>
double laneStepsPerSecond(int repeat, long long iterations, double first, double spacing, Step step) {
    using lanes::Real;
    double sink = 0.0;
    double const s = medianSeconds(repeat, [&] {
        std::array<Real, chains> a;
        for (int c = 0; c < chains; ++c) a[static_cast<std::size_t>(c)] = lanes::broadcast(first + spacing * c);
        for (long long k = 0; k < iterations; ++k) {
            for (auto& x : a) x = step(x);
        }
        Real total{};
        for (auto const& x : a) total += x;
        sink += total[0];
    });
    if (!std::isfinite(sink)) std::abort();
    return static_cast<double>(lanes::width) * chains * static_cast<double>(iterations) / s;
}

/// Fused multiply-adds of lanes on 12 independent chains (more than the units' latency times
/// their count): the multiply-add units' peak [flop/s].
double fmaPeak(int repeat) {
    lanes::Real const b = lanes::broadcast(0.999999), d = lanes::broadcast(1e-7);
    // x b + d is contracted into one fused multiply-add: 2 flops a lane.
    return 2.0 * laneStepsPerSecond<12>(repeat, 50'000'000, 1.0, 0.01, [b, d](lanes::Real x) { return x * b + d; });
}

/// Square roots of lanes on 8 independent chains: the divider's throughput [roots/s].
double sqrtThroughput(int repeat) {
    lanes::Real const one = lanes::broadcast(1.0);
    // Each chain stays near 2.6: no overflow.
    return laneStepsPerSecond<8>(repeat, 4'000'000, 2.0, 1.0, [one](lanes::Real x) { return lanes::sqrt(x) + one; });
}

/// a[i] = b[i] + s c[i] over n doubles: bytes per second counting 24 bytes an element (the
/// write's line fill besides, 32).
double triad(std::size_t n, int repeat, int passes) {
    std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
    double const s = medianSeconds(repeat, [&] {
        for (int p = 0; p < passes; ++p) {
            double const scale = 0.5 + 1e-9 * p;
            for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + scale * c[i];
            asm volatile("" : : "r"(a.data()) : "memory");
        }
    });
    return 24.0 * static_cast<double>(n) * passes / s;
}

/// The operations of one contact of `Law`: its contact body (normal force, the tangential
/// spring's turn and cap) and, for a wet law, the bridge's viscous force and the sum (the
/// capillary pull in contact is the pair's constant, -kappa sqrt(R_i R_j): no operation).
template <class Law>
lanes::OperationCount contactOperations(Law const& law) {
    using lanes::Counted;
    lanes::counted = {};
    Counted const overlap = 1e-6, rate = -0.01, vx = 0.01, vy = 0.002, vz = 0.0;
    Counted sx = 1e-9, sy = 2e-9, sz = 0.0, fx, fy, fz, contactForce;
    std::array<Counted, Law::normalColumns> nc{};
    std::array<Counted, Law::tangentialColumns> tc{};
    decltype(law.tangential)::advance(Counted(1.0), Counted(0.0), Counted(0.0), vx, vy, vz, 1.2e-7, overlap, sx, sy, sz);
    law.contactBody(true, overlap, rate, vx, vy, vz, nc, tc, law.tangential.compliance(), contactForce, sx, sy, sz, fx, fy, fz);
    if constexpr (Law::hasViscous) {
        Counted const total = contactForce + Counted(-0.1) + law.viscous(-overlap, rate, Counted(4e-4), Counted(5e-4));
        (void)total;
    }
    return lanes::counted;
}

/// The operations of a bridge held apart (the wet law's evaluateApart): the pull's exponential
/// and the viscous force.
lanes::OperationCount bridgeOperations(contact::WetContact const& law) {
    using lanes::Counted;
    lanes::counted = {};
    Counted const gap = 2e-5, rate = 0.01, pull = 0.1, inverseDecay = 1e4;
    Counted const capillary = -pull * lanes::exp(-gap * inverseDecay);  // RichefeuCapillary's lanes form
    Counted const total = capillary + law.viscous(gap, rate, Counted(4e-4), Counted(5e-4));
    (void)total;
    return lanes::counted;
}

}  // namespace

int main(int argc, char** argv) {
    int repeat = 5;
    for (int k = 1; k < argc; ++k) {
        std::string const a = argv[k];
        if (a == "--repeat" && k + 1 < argc) repeat = std::max(1, std::atoi(argv[++k]));
        else {
            std::fprintf(stderr, "usage: roofline [--repeat N]\n");
            return 2;
        }
    }
    std::printf("lanes: %d doubles (%s)\n", lanes::width,
                lanes::width == 8 ? "AVX-512" : lanes::width == 4 ? "AVX2" : "SSE2");
    double const peak = fmaPeak(repeat);
    std::printf("fused multiply-add peak, one core: %.3g flop/s\n", peak);
    std::printf("square roots of lanes, one core: %.3g roots/s\n", sqrtThroughput(repeat));
    std::printf("memory bandwidth (triad, 3 x 128 MiB), one core: %.3g B/s (24 B an element)\n",
                triad(std::size_t{1} << 24, repeat, 2));
    std::printf("L2 bandwidth (triad, 3 x 64 KiB, 4,000 passes), one core: %.3g B/s\n", triad(8192, repeat, 4000));
    auto const dryLaw = [] {
        contact::DryContact law{};
        law.normal = {1e6, 0.5};
        law.tangential = {8e5, 0.5, 0.4};
        return law;
    }();
    contact::WetContact wetLaw{};
    wetLaw.normal = dryLaw.normal;
    wetLaw.tangential = dryLaw.tangential;
    wetLaw.cohesion = {0.125, 1.214e-12, 0.9, 1e-4};
    wetLaw.viscous = {0.2, 1.0667e-6};
    for (auto const& [name, ops] : {std::pair{"dry law, one contact", contactOperations(dryLaw)},
                                    std::pair{"wet law, one contact", contactOperations(wetLaw)},
                                    std::pair{"wet law, one bridge apart", bridgeOperations(wetLaw)}}) {
        std::printf("%s: %lld flops (%lld add, %lld mul, %lld div, %lld sqrt), %lld compares\n", name, ops.flops(), ops.add,
                    ops.mul, ops.div, ops.sqrt, ops.compare);
    }
    return 0;
}
