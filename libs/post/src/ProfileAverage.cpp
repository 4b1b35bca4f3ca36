#include "dem/post/ProfileAverage.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace dem::post {

MeanAndError meanAndError(std::vector<double> const& values) {
    double sum = 0.0;
    int n = 0;
    for (double v : values) {
        if (std::isnan(v)) continue;
        sum += v;
        ++n;
    }
    double const nan = std::numeric_limits<double>::quiet_NaN();
    if (n == 0) return {nan, nan};
    double const mean = sum / n;
    if (n == 1) return {mean, nan};
    double squares = 0.0;
    for (double v : values) {
        if (!std::isnan(v)) squares += (v - mean) * (v - mean);
    }
    return {mean, std::sqrt(squares / (n - 1)) / std::sqrt(static_cast<double>(n))};
}

ProfileAverage averageProfiles(std::vector<FrameProfile> const& frames, LayerProfileSettings const& settings) {
    if (frames.empty()) throw std::invalid_argument("no frame to average");
    std::size_t const n = frames.front().layers.size();
    for (auto const& f : frames) {
        if (f.layers.size() != n) throw std::invalid_argument("frames with different layer counts cannot be averaged");
    }
    auto const over = [&](std::function<double(FrameProfile const&)> const& value) {
        std::vector<double> v;
        v.reserve(frames.size());
        for (auto const& f : frames) v.push_back(value(f));
        return meanAndError(v);
    };
    ProfileAverage a;
    for (auto const& f : frames) a.times.push_back(f.time);
    a.means = frames.front().means;
    a.velocityUnit = frames.front().velocityUnit;
    a.layers.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        auto const layer = [k](FrameProfile const& f) -> LayerAverages const& { return f.layers[k]; };
        int const index = static_cast<int>(k);
        auto& out = a.layers[k];
        out.z = over([&](FrameProfile const& f) { return f.grid.centre(index); });
        out.zByD = over([&](FrameProfile const& f) { return (f.grid.centre(index) - f.extent.baseZ) / f.means.meanDiameter; });
        out.packingFraction = over([&](FrameProfile const& f) { return layer(f).packingFraction; });
        out.vx = over([&](FrameProfile const& f) { return layer(f).velocity.x(); });
        out.vxNorm = over([&](FrameProfile const& f) { return layer(f).velocity.x() / f.velocityUnit; });
        out.vNorm = over([&](FrameProfile const& f) { return layer(f).velocity.norm() / f.velocityUnit; });
        out.temperatureNorm = over([&](FrameProfile const& f) {
            return layer(f).temperature / (f.gravity * f.means.meanDiameter);
        });
        out.coordination = over([&](FrameProfile const& f) { return layer(f).coordination; });
    }
    a.extent.baseZ = over([](FrameProfile const& f) { return f.extent.baseZ; }).mean;
    a.surfaceZ = over([](FrameProfile const& f) { return f.extent.surfaceZ; });
    a.extent.surfaceZ = a.surfaceZ.mean;
    a.extent.bulkPackingFraction = over([](FrameProfile const& f) { return f.extent.bulkPackingFraction; }).mean;
    a.flowHeight = over([](FrameProfile const& f) { return f.extent.height(); });
    a.surfaceVelocityNorm = over([](FrameProfile const& f) { return f.surfaceVelocityNorm(); });
    a.grid = LayerGrid(a.extent.baseZ, a.extent.surfaceZ, static_cast<int>(n));
    a.regions = findRegions(a.vx(), a.grid, settings.rule(a.velocityUnit));
    return a;
}

std::vector<double> ProfileAverage::vx() const {
    std::vector<double> v;
    v.reserve(layers.size());
    for (auto const& layer : layers) v.push_back(layer.vx.mean);
    return v;
}

}  // namespace dem::post
