#include "dem/post/FlowExtent.hpp"

#include "dem/post/SphereSlab.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

namespace dem::post {

double baseHeight(ParticleArrays const& p, BaseSurface base) {
    if (p.empty()) throw std::invalid_argument("no grain: no base");
    double sum = 0.0, highest = -std::numeric_limits<double>::infinity();
    Index fixedCount = 0;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] == 0) continue;
        double const top = p.position(2, i) + p.radius[i];
        sum += top;
        highest = std::max(highest, top);
        ++fixedCount;
    }
    if (fixedCount == 0) return (p.position.row(2).transpose() - p.radius).minCoeff();
    return base == BaseSurface::highestTop ? highest : sum / static_cast<double>(fixedCount);
}

double slabPackingFraction(ParticleArrays const& p, double area, double lower, double upper) {
    double volume = 0.0;
    for (Index i = 0; i < p.size(); ++i) volume += sphereVolumeInSlab(p.position(2, i), p.radius[i], lower, upper);
    return volume / (area * (upper - lower));
}

FlowExtent findFlowExtent(ParticleArrays const& p, double area, double meanDiameter, BaseSurface base) {
    if (p.empty()) throw std::invalid_argument("no grain: no flow");
    if (!(area > 0.0)) throw std::invalid_argument("the cross-section area must be > 0");
    if (!(meanDiameter > 0.0)) throw std::invalid_argument("the mean diameter must be > 0");
    FlowExtent extent;
    extent.baseZ = baseHeight(p, base);
    double const d = meanDiameter;
    double const highestTop = (p.position.row(2).transpose() + p.radius).maxCoeff();
    if (!(highestTop > extent.baseZ)) throw std::invalid_argument("no grain reaches above the top of the base");

    // The samples z_k = baseZ + d/2 + k d/4 (k >= 0), whose slabs [z_k - d/2, z_k + d/2] are the
    // quarter slabs k..k+3 of height d/4 stacked from baseZ. The grains' volumes go into the
    // quarter slabs they overlap, kept sparse: a grain that has flown far away costs nothing.
    double const step = 0.25 * d;
    std::map<std::int64_t, double> quarter;
    for (Index i = 0; i < p.size(); ++i) {
        double const z = p.position(2, i), r = p.radius[i];
        if (z + r <= extent.baseZ) continue;
        auto const first = static_cast<std::int64_t>(std::floor((std::max(z - r, extent.baseZ) - extent.baseZ) / step));
        auto const last = static_cast<std::int64_t>(std::floor((z + r - extent.baseZ) / step));
        for (std::int64_t j = first; j <= last; ++j) {
            double const lower = extent.baseZ + static_cast<double>(j) * step;
            double const v = sphereVolumeInSlab(z, r, lower, lower + step);
            if (v > 0.0) quarter[j] += v;
        }
    }
    auto const volume = [&](std::int64_t j) {
        auto const it = quarter.find(j);
        return it == quarter.end() ? 0.0 : it->second;
    };
    std::map<std::int64_t, double> sample;  // k -> phi_d(z_k), where it is not 0
    for (auto const& [j, v] : quarter) {
        for (std::int64_t k = std::max<std::int64_t>(0, j - 3); k <= j; ++k) {
            if (sample.count(k) == 0) sample[k] = (volume(k) + volume(k + 1) + volume(k + 2) + volume(k + 3)) / (area * d);
        }
    }
    for (auto const& [k, phi] : sample) extent.bulkPackingFraction = std::max(extent.bulkPackingFraction, phi);
    double const half = 0.5 * extent.bulkPackingFraction;

    // Scanning down from the top, the first sample at or above half; the one above it is below.
    std::int64_t top = 0;
    for (auto it = sample.rbegin(); it != sample.rend(); ++it) {
        if (it->second >= half) {
            top = it->first;
            break;
        }
    }
    auto const phi = [&](double z) { return slabPackingFraction(p, area, z - 0.5 * d, z + 0.5 * d); };
    double below = extent.baseZ + 0.5 * d + static_cast<double>(top) * step;  // phi_d >= half
    double above = below + step;                                               // phi_d < half
    for (int iteration = 0; iteration < 100 && above - below > 1e-12 * d; ++iteration) {
        double const middle = 0.5 * (below + above);
        (phi(middle) >= half ? below : above) = middle;
    }
    extent.surfaceZ = 0.5 * (below + above);
    return extent;
}

}  // namespace dem::post
