#include "dem/post/FrameProfile.hpp"

#include "dem/post/TouchingContacts.hpp"

#include <stdexcept>

namespace dem::post {

std::vector<double> FrameProfile::vx() const {
    std::vector<double> v;
    v.reserve(layers.size());
    for (auto const& layer : layers) v.push_back(layer.velocity.x());
    return v;
}

double FrameProfile::surfaceVelocityNorm() const { return layers.back().velocity.x() / velocityUnit; }

FrameProfile profileFrame(ParticleArrays const& p, ContactArrays const* contacts, Box const& box, double gravity,
                          LayerProfileSettings const& settings, double time) {
    if (!(gravity > 0.0)) throw std::invalid_argument("g must be > 0 to normalise by sqrt(g <d>)");
    FrameProfile f;
    f.time = time;
    f.gravity = gravity;
    f.means = sampleMeans(p);
    f.velocityUnit = velocityUnit(gravity, f.means);
    f.section = crossSection(p, box);
    f.extent = findFlowExtent(p, f.section.area(), f.means.meanDiameter, settings.base);
    f.grid = LayerGrid(f.extent.baseZ, f.extent.surfaceZ, settings.nLayers);
    f.hasContacts = contacts != nullptr;
    std::vector<int> const counts = contacts ? touchingContactsPerGrain(p, *contacts, box) : std::vector<int>{};
    f.layers = layerAverages(p, f.grid, f.section.area(), counts);
    f.regions = findRegions(f.vx(), f.grid, settings.rule(f.velocityUnit));
    f.normalizedKE = normalizedKineticEnergy(p, gravity);
    return f;
}

}  // namespace dem::post
