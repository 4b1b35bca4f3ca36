#include "dem/post/FlowExtent.hpp"

#include "dem/post/SphereSlab.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
    auto const phi = [&](double z) { return slabPackingFraction(p, area, z - 0.5 * d, z + 0.5 * d); };

    // Samples every <d>/4 from baseZ + <d>/2 to the first height whose slab lies above every grain.
    double const step = 0.25 * d;
    double const first = extent.baseZ + 0.5 * d;
    auto const count = static_cast<int>(std::ceil((highestTop + 0.5 * d - first) / step)) + 1;
    std::vector<double> samples(static_cast<std::size_t>(std::max(count, 2)));
    for (std::size_t k = 0; k < samples.size(); ++k) samples[k] = phi(first + static_cast<double>(k) * step);
    extent.bulkPackingFraction = *std::max_element(samples.begin(), samples.end());
    double const half = 0.5 * extent.bulkPackingFraction;

    // The top sample is empty (below half); scan down to the first sample at or above half.
    std::size_t k = samples.size() - 1;
    while (k > 0 && samples[k] < half) --k;
    double below = first + static_cast<double>(k) * step;   // phi_d >= half
    double above = below + step;                             // phi_d < half
    for (int iteration = 0; iteration < 100 && above - below > 1e-12 * d; ++iteration) {
        double const middle = 0.5 * (below + above);
        (phi(middle) >= half ? below : above) = middle;
    }
    extent.surfaceZ = 0.5 * (below + above);
    return extent;
}

}  // namespace dem::post
