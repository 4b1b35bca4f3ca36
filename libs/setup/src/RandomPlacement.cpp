#include "dem/setup/RandomPlacement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace dem::setup {

ParticleArrays randomPlacement(std::vector<double> const& diameters, Eigen::Vector3d const& lower,
                               Eigen::Vector3d const& upper, Random& random, int maxAttempts) {
    auto const n = static_cast<Index>(diameters.size());
    ParticleArrays p;
    p.resize(n);
    if (n == 0) return p;
    double const dMax = *std::max_element(diameters.begin(), diameters.end());
    // A grid of cells of width dMax: a sphere can only overlap spheres of the 27 cells around it.
    Eigen::Vector3d const length = upper - lower;
    std::array<int, 3> dims{};
    for (int a = 0; a < 3; ++a) dims[static_cast<std::size_t>(a)] = std::max(1, static_cast<int>(length[a] / dMax));
    std::vector<std::vector<Index>> cells(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
    auto cellIndex = [&](Eigen::Vector3d const& x, int a) {
        return std::clamp(static_cast<int>((x[a] - lower[a]) / length[a] * dims[static_cast<std::size_t>(a)]), 0,
                          dims[static_cast<std::size_t>(a)] - 1);
    };

    std::vector<Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return diameters[static_cast<std::size_t>(a)] > diameters[static_cast<std::size_t>(b)]; });
    for (Index k : order) {
        double const r = 0.5 * diameters[static_cast<std::size_t>(k)];
        bool placed = false;
        for (int attempt = 0; attempt < maxAttempts && !placed; ++attempt) {
            Eigen::Vector3d x;
            for (int a = 0; a < 3; ++a) x[a] = random.uniform(lower[a] + r, upper[a] - r);
            std::array<int, 3> c{cellIndex(x, 0), cellIndex(x, 1), cellIndex(x, 2)};
            bool free = true;
            for (int dz = -1; dz <= 1 && free; ++dz) {
                for (int dy = -1; dy <= 1 && free; ++dy) {
                    for (int dx = -1; dx <= 1 && free; ++dx) {
                        int const cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
                        if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2]) continue;
                        for (Index j : cells[static_cast<std::size_t>((cz * dims[1] + cy) * dims[0] + cx)]) {
                            double const reach = r + p.radius[j];
                            if ((x - p.position.col(j)).squaredNorm() < reach * reach) {
                                free = false;
                                break;
                            }
                        }
                    }
                }
            }
            if (!free) continue;
            p.position.col(k) = x;
            p.radius[k] = r;
            cells[static_cast<std::size_t>((c[2] * dims[1] + c[1]) * dims[0] + c[0])].push_back(k);
            placed = true;
        }
        if (!placed) {
            throw std::runtime_error("random placement: no free place for grain " + std::to_string(k) + " of diameter " +
                                     std::to_string(diameters[static_cast<std::size_t>(k)]) + " m after " +
                                     std::to_string(maxAttempts) + " tries; start from a lower packing fraction");
        }
    }
    for (Index i = 0; i < n; ++i) p.id[static_cast<std::size_t>(i)] = i;
    return p;
}

}  // namespace dem::setup
