// ghostCounts [OUTPUT.dat]: what a parallel run of the paper's chute would exchange, from the
// decomposition itself (docs/studies/decomposition/README.md). Two samples at the paper's depth
// (27 <d>, grains uniform by volume on [0.8, 1.6] mm, packing fraction 0.6): the full-size one
// (19,628 grains, 28.6 mm square) and one of 1e6 grains on a base 51 times larger. Each is cut
// n x n (method simple, 4 to 1024 subdomains, as long as a subdomain is as wide as the reach) and
// every subdomain's ghosts counted (dem::app::countGhosts: the other subdomains' grains within the
// interaction range plus skin of its box, across the periodic seams). The grains sit on a jittered
// lattice: the counts depend on the number density and the reach, not on the arrangement.

#include "dem/app/Decomposition.hpp"
#include "dem/core/SampleMeans.hpp"
#include "dem/setup/Random.hpp"
#include "dem/setup/SizeDistribution.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <numeric>
#include <string>

namespace {

struct Sample {
    std::string name;
    dem::ParticleArrays grains;
    dem::Box box;
    double meanDiameter = 0.0;
};

/// N grains of [dMin, dMax] (uniform by volume) on a jittered lattice of an L x L x H box at
/// packing fraction 0.6, periodic in x and y.
Sample makeSample(std::string name, std::size_t n, double depth, double dMin, double dMax) {
    dem::setup::Random random(1);
    auto const diameters = dem::setup::volumeUniformDiameters(n, dMin, dMax, random);
    double solid = 0.0;
    for (double const d : diameters) solid += std::numbers::pi / 6.0 * d * d * d;
    double const side = std::sqrt(solid / 0.6 / depth);
    double const spacing = std::cbrt(side * side * depth / static_cast<double>(n));
    auto const across = std::max<long>(1, std::lround(side / spacing));
    Sample s{std::move(name), {}, dem::Box{side, side}, 0.0};
    s.grains.resize(static_cast<dem::Index>(n));
    double const step = side / static_cast<double>(across);
    for (std::size_t k = 0; k < n; ++k) {
        auto const i = static_cast<long>(k) % across, j = (static_cast<long>(k) / across) % across,
                   l = static_cast<long>(k) / (across * across);
        Eigen::Vector3d const site((static_cast<double>(i) + 0.5) * step, (static_cast<double>(j) + 0.5) * step,
                                   (static_cast<double>(l) + 0.5) * spacing);
        Eigen::Vector3d const jitter(random.uniform(-0.25, 0.25), random.uniform(-0.25, 0.25), random.uniform(-0.25, 0.25));
        s.grains.position.col(static_cast<dem::Index>(k)) = s.box.wrap(site + step * jitter);
        s.grains.radius[static_cast<dem::Index>(k)] = 0.5 * diameters[k];
        s.grains.id[k] = static_cast<dem::GrainId>(k);
    }
    s.meanDiameter = dem::sampleMeans(s.grains).meanDiameter;
    return s;
}

}  // namespace

int main(int argc, char* argv[]) {
    std::string const output = argc > 1 ? argv[1] : "ghosts.dat";
    double const dMin = 0.8e-3, dMax = 1.6e-3, depth = 28.6e-3;
    std::vector<Sample> samples;
    samples.push_back(makeSample("fullSize", 19628, depth, dMin, dMax));
    samples.push_back(makeSample("million", 1000000, depth, dMin, dMax));
    std::ofstream table(output);
    table << "# sample grains subdomains n widthByD reachByD grainsPerSubdomain ghostsMean ghostsMax ghostFractionMax"
             " sourcesMax seconds\n";
    std::printf("%-9s %8s %10s %4s %8s %8s %10s %10s %9s %9s %7s\n", "sample", "grains", "subdomains", "n", "width/<d>",
                "reach/<d>", "grains/sub", "ghosts", "ghostsMax", "fraction", "sources");
    for (Sample const& s : samples) {
        // The wet tutorial's reach: 2 R_max + d_rupt + skin, with d_rupt = (0.1 <d>) (the default
        // bridge volume (0.1 <d>)^3, theta = 0) and the default skin 0.1 d_min.
        double const reach = dMax + 0.1 * s.meanDiameter + 0.1 * dMin;
        for (int n = 2; n * n <= 1024; n *= 2) {
            dem::app::Decomposition cut;
            cut.subdomains = n * n;
            cut.n = {n, n};
            cut.width = {s.box.periodX / n, s.box.periodY / n};
            if (cut.width[0] < reach) break;
            auto const start = std::chrono::steady_clock::now();
            auto const counted = dem::app::countGhosts(cut, s.grains, s.box, reach);
            double const seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            double fraction = 0.0;
            for (std::size_t k = 0; k < counted.own.size(); ++k) {
                fraction = std::max(fraction, static_cast<double>(counted.ghosts[k]) /
                                                  static_cast<double>(std::max<dem::Index>(1, counted.own[k])));
            }
            double const mean = std::accumulate(counted.ghosts.begin(), counted.ghosts.end(), 0.0) / cut.subdomains;
            auto const most = *std::max_element(counted.ghosts.begin(), counted.ghosts.end());
            int const sources = *std::max_element(counted.sources.begin(), counted.sources.end());
            double const perSubdomain = static_cast<double>(s.grains.size()) / cut.subdomains;
            std::printf("%-9s %8lld %10d %4d %8.2f %8.2f %10.0f %10.0f %9lld %9.3f %7d\n", s.name.c_str(),
                        static_cast<long long>(s.grains.size()), cut.subdomains, n, cut.width[0] / s.meanDiameter,
                        reach / s.meanDiameter, perSubdomain, mean, static_cast<long long>(most), fraction, sources);
            table << s.name << " " << s.grains.size() << " " << cut.subdomains << " " << n << " " << cut.width[0] / s.meanDiameter
                  << " " << reach / s.meanDiameter << " " << perSubdomain << " " << mean << " " << most << " " << fraction << " "
                  << sources << " " << seconds << "\n";
        }
    }
    std::cout << "-> " << output << "\n";
    return 0;
}
