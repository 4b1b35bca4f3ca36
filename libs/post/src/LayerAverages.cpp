#include "dem/post/LayerAverages.hpp"

#include "dem/post/SphereSlab.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace dem::post {

namespace {

/// The layers that the sphere [z - R, z + R] may overlap, clipped to the grid.
std::pair<int, int> layerSpan(LayerGrid const& grid, double z, double radius) {
    double const t = grid.thickness();
    int const first = static_cast<int>(std::floor((z - radius - grid.bottom) / t));
    int const last = static_cast<int>(std::floor((z + radius - grid.bottom) / t));
    return {std::max(first, 0), std::min(last, grid.count - 1)};
}

/// Calls visit(k, volumeInLayer, fraction) for every layer k that grain i overlaps.
template <class Visit>
void forEachLayerOf(ParticleArrays const& p, LayerGrid const& grid, Index i, Visit&& visit) {
    double const z = p.position(2, i), r = p.radius[i];
    double const whole = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    auto const [first, last] = layerSpan(grid, z, r);
    for (int k = first; k <= last; ++k) {
        double const v = sphereVolumeInSlab(z, r, grid.lower(k), grid.upper(k));
        if (v > 0.0) visit(static_cast<std::size_t>(k), v, v / whole);
    }
}

}  // namespace

std::vector<LayerAverages> layerAverages(ParticleArrays const& p, LayerGrid const& grid, double area,
                                         std::vector<int> const& contactsPerGrain) {
    if (!(area > 0.0)) throw std::invalid_argument("the cross-section area must be > 0");
    bool const counted = !contactsPerGrain.empty();
    if (counted && contactsPerGrain.size() != static_cast<std::size_t>(p.size())) {
        throw std::invalid_argument("one contact count per grain is needed");
    }
    auto const n = static_cast<std::size_t>(grid.count);
    std::vector<LayerAverages> layers(n);
    std::vector<double> solid(n, 0.0), contacts(n, 0.0);
    std::vector<Eigen::Vector3d> momentum(n, Eigen::Vector3d::Zero());

    // First pass: volumes, masses, momenta and contact counts.
    for (Index i = 0; i < p.size(); ++i) {
        bool const mobile = p.fixed[static_cast<std::size_t>(i)] == 0;
        forEachLayerOf(p, grid, i, [&](std::size_t k, double volume, double fraction) {
            solid[k] += volume;
            if (!mobile) return;
            double const w = p.mass[i] * fraction;
            layers[k].mobileGrains += fraction;
            layers[k].mobileMass += w;
            momentum[k] += w * p.velocity.col(i);
            if (counted) contacts[k] += fraction * contactsPerGrain[static_cast<std::size_t>(i)];
        });
    }
    double const nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < n; ++k) {
        auto& layer = layers[k];
        layer.packingFraction = solid[k] / (area * (grid.upper(static_cast<int>(k)) - grid.lower(static_cast<int>(k))));
        bool const hasMass = layer.mobileMass > 0.0;
        layer.velocity = hasMass ? Eigen::Vector3d(momentum[k] / layer.mobileMass) : Eigen::Vector3d::Constant(nan);
        layer.coordination = counted && layer.mobileGrains > 0.0 ? contacts[k] / layer.mobileGrains : nan;
        layer.temperature = hasMass ? 0.0 : nan;
    }

    // Second pass: fluctuations about each layer's mean velocity.
    for (Index i = 0; i < p.size(); ++i) {
        if (p.fixed[static_cast<std::size_t>(i)] != 0) continue;
        forEachLayerOf(p, grid, i, [&](std::size_t k, double, double fraction) {
            if (!(layers[k].mobileMass > 0.0)) return;
            double const w = p.mass[i] * fraction;
            layers[k].temperature += w * (p.velocity.col(i) - layers[k].velocity).squaredNorm();
        });
    }
    for (auto& layer : layers) {
        if (layer.mobileMass > 0.0) layer.temperature /= 3.0 * layer.mobileMass;
    }
    return layers;
}

}  // namespace dem::post
