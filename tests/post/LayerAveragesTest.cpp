// What the layers hold (LayerAverages.hpp): the exact packing fraction of a simple-cubic lattice,
// mass-weighted velocities and granular temperature computed by hand, grains shared between
// layers by volume, grains across the periodic boundary counted once, and coordination numbers
// from touching pairs (nearest image).

#include "Lattice.hpp"

#include "dem/core/ContactArrays.hpp"
#include "dem/post/FrameProfile.hpp"
#include "dem/post/LayerAverages.hpp"
#include "dem/post/TouchingContacts.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace dem::post;
using dem::test::periodicCell;
using dem::test::simpleCubic;
using dem::test::simpleCubicPackingFraction;

constexpr double d = 1e-3;
constexpr int n = 4;
constexpr double area = n * d * n * d;

TEST(LayerAverages, ASimpleCubicLatticeHasItsExactPackingFractionInEveryLayer) {
    int const layers = 8;
    auto const p = simpleCubic(n, layers, d);
    // Layers one spacing thick, and half a spacing thick (each holds half of every sphere of its
    // lattice layer): pi/6 in each (one sphere of volume pi d^3/6 per cube d^3).
    for (int count : {layers, 2 * layers, layers / 2}) {
        LayerGrid const grid(d, d + layers * d, count);
        auto const averages = layerAverages(p, grid, area, {});
        for (int k = 0; k < count; ++k) {
            EXPECT_NEAR(averages[static_cast<std::size_t>(k)].packingFraction, simpleCubicPackingFraction, 1e-12)
                << count << " layers, layer " << k;
        }
    }
    // Through the whole pipeline (surface found, 20 layers of 0.4 d): the interior pairs of layers
    // are not aligned with the lattice, but every stretch of 5 layers (2 d) holds two lattice layers.
    auto const frame = profileFrame(p, nullptr, periodicCell(n, d), 9.81, LayerProfileSettings{});
    double twoSpacings = 0.0;
    for (int k = 5; k < 10; ++k) twoSpacings += frame.layers[static_cast<std::size_t>(k)].packingFraction / 5;
    EXPECT_NEAR(twoSpacings, simpleCubicPackingFraction, 1e-9);
}

TEST(LayerAverages, GrainsAcrossThePeriodicBoundaryAreCountedOnce) {
    int const layers = 4;
    auto p = simpleCubic(n, layers, d);
    LayerGrid const grid(d, d + layers * d, layers);
    // Move the lattice by half a spacing in x and y so that its first column and row straddle the
    // seams at 0, and move some grains by whole periods (unwrapped positions, as a solver may keep).
    for (dem::Index i = 0; i < p.size(); ++i) {
        p.position(0, i) -= 0.5 * d;
        p.position(1, i) -= 0.5 * d;
        if (i % 3 == 0) p.position(0, i) += 2 * n * d;
        if (i % 5 == 0) p.position(1, i) -= n * d;
    }
    for (auto const& layer : layerAverages(p, grid, area, {})) {
        EXPECT_NEAR(layer.packingFraction, simpleCubicPackingFraction, 1e-12);
        EXPECT_NEAR(layer.mobileGrains, n * n, 1e-12);  // 16 grains per layer, each once
    }
}

TEST(LayerAverages, VelocityIsMassWeightedAndTemperatureIsItsSpread) {
    // One layer [0, 10 mm] holding a grain of radius 2 mm (8 m) at +1 m/s and one of radius 1 mm
    // (m) at -1 m/s: V = (8 - 1) / 9 = 7/9 m/s; T = (8 (2/9)^2 + (16/9)^2) / (3 * 9) = 32/243 m^2/s^2.
    dem::ParticleArrays p;
    p.resize(2);
    p.id = {1, 2};
    p.radius << 2e-3, 1e-3;
    p.position.col(0) << 0, 0, 5e-3;
    p.position.col(1) << 3e-3, 0, 5e-3;
    p.velocity.col(0) << 1, 0, 0;
    p.velocity.col(1) << -1, 0, 0;
    p.setDensity(2600.0);
    auto const layer = layerAverages(p, LayerGrid(0.0, 10e-3, 1), 1e-4, {}).front();
    EXPECT_NEAR(layer.velocity.x(), 7.0 / 9.0, 1e-14);
    EXPECT_NEAR(layer.velocity.y(), 0.0, 1e-14);
    EXPECT_NEAR(layer.temperature, 32.0 / 243.0, 1e-14);
    EXPECT_NEAR(layer.mobileGrains, 2.0, 1e-14);
}

TEST(LayerAverages, AGrainCutByALayerBoundaryIsShared) {
    // A grain centred on the boundary between two layers gives half its volume and mass to each;
    // a second grain wholly in the upper layer sets that layer's velocity apart.
    dem::ParticleArrays p;
    p.resize(2);
    p.id = {1, 2};
    p.radius << 1e-3, 1e-3;
    p.position.col(0) << 0, 0, 4e-3;  // on the boundary z = 4 mm of the layers [0,4], [4,8] mm
    p.position.col(1) << 5e-3, 0, 6e-3;
    p.velocity.col(0) << 2, 0, 0;
    p.velocity.col(1) << 0.5, 0, 0;
    p.setDensity(2600.0);
    auto const layers = layerAverages(p, LayerGrid(0.0, 8e-3, 2), 1e-4, {});
    EXPECT_NEAR(layers[0].mobileGrains, 0.5, 1e-14);
    EXPECT_NEAR(layers[1].mobileGrains, 1.5, 1e-14);
    EXPECT_NEAR(layers[0].velocity.x(), 2.0, 1e-14);
    EXPECT_NEAR(layers[1].velocity.x(), (0.5 * 2.0 + 1.0 * 0.5) / 1.5, 1e-14);  // equal masses
}

/// Every nearest-neighbour pair of a lattice whose grains overlap by 1e-6 d, periodic images
/// included, plus the diagonal pairs at sqrt(2) d (liquid bridges across a gap, not in contact).
dem::ContactArrays latticePairs(dem::ParticleArrays const& p, dem::Box const& box, double spacing) {
    dem::ContactArrays c;
    std::vector<std::array<dem::GrainId, 2>> ids;
    for (dem::Index i = 0; i < p.size(); ++i) {
        for (dem::Index j = i + 1; j < p.size(); ++j) {
            double const distance = box.minimumImage(p.position.col(i) - p.position.col(j)).norm();
            bool const neighbour = std::abs(distance - spacing) < 1e-6 * spacing;
            bool const diagonal = std::abs(distance - std::sqrt(2.0) * spacing) < 1e-6 * spacing;
            if (neighbour || diagonal) ids.push_back({p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]});
        }
    }
    c.resize(static_cast<dem::Index>(ids.size()));
    c.ids = ids;
    return c;
}

TEST(LayerAverages, CoordinationCountsTouchingPairsAcrossThePeriodicBoundary) {
    int const layers = 4;
    auto p = simpleCubic(n, layers, d);
    p.radius *= 1.0 + 1e-6;  // neighbours overlap slightly: in contact
    p.setDensity(2600.0);
    auto const box = periodicCell(n, d);
    auto const contacts = latticePairs(p, box, d);
    auto const perGrain = touchingContactsPerGrain(p, contacts, box);
    // A base grain touches 4 base neighbours and the grain above; every mobile grain touches 4
    // lateral neighbours (those across a seam through the nearest image), the one below and the
    // one above, except in the top layer, which has nothing above.
    for (dem::Index i = 0; i < p.size(); ++i) {
        int const layer = static_cast<int>(i / (n * n));
        int const expected = layer == layers ? 5 : 6 - (layer == 0 ? 1 : 0);
        EXPECT_EQ(perGrain[static_cast<std::size_t>(i)], expected) << "grain " << i << " in layer " << layer;
    }
    auto const averages = layerAverages(p, LayerGrid(d, d + layers * d, layers), area, perGrain);
    EXPECT_NEAR(averages[0].coordination, 6.0, 1e-5);  // the spheres reach 1e-6 d into the next layer
    EXPECT_NEAR(averages[3].coordination, 5.0, 1e-5);
    // Without the nearest image, the pairs across the seams would not touch.
    EXPECT_TRUE(touching(p, box, 0, 3 * n));       // columns 0 and 3 of a 4-column cell
    EXPECT_FALSE(touching(p, dem::Box{}, 0, 3 * n));
}

TEST(LayerAverages, WithoutContactsTheCoordinationIsNaN) {
    auto const p = simpleCubic(n, 2, d);
    auto const layers = layerAverages(p, LayerGrid(d, 3 * d, 2), area, {});
    EXPECT_TRUE(std::isnan(layers[0].coordination));
}

TEST(LayerAverages, AContactNamingAnUnknownGrainIsAnError) {
    auto const p = simpleCubic(n, 1, d);
    dem::ContactArrays c;
    c.resize(1);
    c.ids[0] = {1000, 99};
    EXPECT_THROW(touchingContactsPerGrain(p, c, periodicCell(n, d)), std::invalid_argument);
}

}  // namespace
