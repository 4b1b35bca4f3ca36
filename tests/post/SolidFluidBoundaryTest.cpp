// The solid-like / fluid-like boundary by the paper's 5 % rule (section 3.1; docs/physics.md 4.9.2;
// SolidFluidBoundary.hpp): prescribed velocity profiles put the boundary where the rule says.

#include "Lattice.hpp"

#include "dem/post/FrameProfile.hpp"
#include "dem/post/SolidFluidBoundary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace {

using namespace dem::post;

LayerGrid const grid(0.0, 20.0, 20);  // 20 layers of thickness 1 (the paper's 20 layers)
BoundaryRule const paperRule{0.05, 0.0};

/// A plug moving at `plug` over a linear shear zone `shearLayers` thick, zero at the base:
/// v_k = plug (k + 1/2) / shearLayers for the layers of the shear zone.
std::vector<double> plugOverShear(int shearLayers, double plug = 0.4) {
    std::vector<double> v(20);
    for (int k = 0; k < 20; ++k) v[static_cast<std::size_t>(k)] = plug * std::min(1.0, (k + 0.5) / shearLayers);
    return v;
}

TEST(SolidFluidBoundary, APlugOverLinearShearHasItsBoundaryAtTheShearZonesTop) {
    // Shear over 6 layers: the layer below the plug moves at 5.5/6 of it, 9 % slower, so the
    // lowest plug layer (6) is the first, scanning down, that is > 5 % faster than the one below.
    auto const r = findRegions(plugOverShear(6), grid, paperRule);
    EXPECT_TRUE(r.boundaryFound);
    EXPECT_EQ(r.firstSolidLayer, 6);
    EXPECT_DOUBLE_EQ(r.boundaryZ, 6.0);
    EXPECT_DOUBLE_EQ(r.solidFraction, 14.0 / 20.0);
    EXPECT_TRUE(r.isSolid(6));
    EXPECT_FALSE(r.isSolid(5));
}

TEST(SolidFluidBoundary, TheRuleResolvesOneLayer) {
    // Shear over 12 layers: the top shear layer moves at 11.5/12 of the plug, only 4.3 % slower,
    // so the boundary goes one layer down, between layers 10 and 11 (11.5/10.5: 9.5 %).
    EXPECT_EQ(findRegions(plugOverShear(12), grid, paperRule).firstSolidLayer, 11);
    // A 4 % threshold sees the 4.3 % step.
    EXPECT_EQ(findRegions(plugOverShear(12), grid, {0.04, 0.0}).firstSolidLayer, 12);
}

TEST(SolidFluidBoundary, AUniformPlugIsSolidLikeThroughout) {
    std::vector<double> const v(20, 0.4);
    auto const r = findRegions(v, grid, paperRule);
    EXPECT_FALSE(r.boundaryFound);
    EXPECT_EQ(r.firstSolidLayer, 0);
    EXPECT_DOUBLE_EQ(r.boundaryZ, 0.0);  // the top of the base
    EXPECT_DOUBLE_EQ(r.solidFraction, 1.0);
}

TEST(SolidFluidBoundary, AFlowShearedToTheSurfaceHasOnlyItsTopLayerSolidLike) {
    // v proportional to height: layer 19 is 19.5/18.5 - 1 = 5.4 % faster than layer 18.
    auto const r = findRegions(plugOverShear(20), grid, paperRule);
    EXPECT_EQ(r.firstSolidLayer, 19);
    EXPECT_DOUBLE_EQ(r.solidFraction, 1.0 / 20.0);
}

TEST(SolidFluidBoundary, ABedAtRestStaysSolidLikeWithAVelocityFloor) {
    // Noise of 1e-5 m/s about zero, alternating: every upward step is 2e-5 m/s, "larger by 5 %"
    // than a velocity of 1e-5 m/s; a floor of 1e-3 m/s (0.01 sqrt(g <d>)) ignores it.
    std::vector<double> v(20);
    for (int k = 0; k < 20; ++k) v[static_cast<std::size_t>(k)] = (k % 2 == 0 ? 1e-5 : -1e-5);
    EXPECT_EQ(findRegions(v, grid, paperRule).firstSolidLayer, 18);  // the literal rule: noise
    auto const r = findRegions(v, grid, {0.05, 1e-3});
    EXPECT_FALSE(r.boundaryFound);
    EXPECT_DOUBLE_EQ(r.solidFraction, 1.0);
    // The floor does not touch a real flow: steps of 0.4 m/s / 6 there.
    EXPECT_EQ(findRegions(plugOverShear(6), grid, {0.05, 1e-3}).firstSolidLayer, 6);
}

TEST(SolidFluidBoundary, ALayerWithoutGrainsNeverMarksTheBoundary) {
    auto v = plugOverShear(6);
    v[15] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(findRegions(v, grid, paperRule).firstSolidLayer, 6);
}

TEST(SolidFluidBoundary, GrainsMovingAsAPlugOverShearGiveTheBoundaryThroughTheWholeAnalysis) {
    // A simple-cubic lattice of 20 mobile layers of 1 mm grains on a fixed layer; every grain of
    // lattice layer k moves down-slope at the profile above (shear over 6 layers, plug 0.4 m/s).
    // With 20 layers the analysis's layers are the lattice layers (the surface is the top of the
    // top layer, FlowExtentTest), so each layer's velocity is its grains'.
    double const d = 1e-3;
    int const n = 3;
    auto p = dem::test::simpleCubic(n, 20, d);
    auto const v = plugOverShear(6);
    for (dem::Index i = 0; i < p.size(); ++i) {
        int const layer = static_cast<int>(i / (n * n)) - 1;  // -1: the base
        if (layer >= 0) p.velocity(0, i) = v[static_cast<std::size_t>(layer)];
    }
    double const g = 9.81;
    LayerProfileSettings paper;
    paper.criterion = BoundaryCriterion::neighbourRatio;
    auto const f = profileFrame(p, nullptr, dem::test::periodicCell(n, d), g, paper);
    EXPECT_NEAR(f.extent.baseZ, d, 1e-15);
    EXPECT_NEAR(f.regions.boundaryZ, d + 6 * d, 1e-9 * d);
    EXPECT_DOUBLE_EQ(f.regions.solidFraction, 0.7);
    // The default, shearRate: the plug's lowest layer shears at half the zone's rate, one layer up.
    auto const byShear = profileFrame(p, nullptr, dem::test::periodicCell(n, d), g, LayerProfileSettings{});
    EXPECT_NEAR(byShear.regions.boundaryZ, d + 7 * d, 1e-9 * d);
    EXPECT_DOUBLE_EQ(byShear.regions.solidFraction, 0.65);
    for (int k = 0; k < 20; ++k) {
        EXPECT_NEAR(f.layers[static_cast<std::size_t>(k)].velocity.x(), v[static_cast<std::size_t>(k)], 1e-9) << k;
    }
    EXPECT_NEAR(f.surfaceVelocityNorm(), 0.4 / std::sqrt(g * d), 1e-9);  // docs/physics.md 5: v / sqrt(g <d>)
    // Every grain of a layer moves alike: no granular temperature.
    EXPECT_NEAR(f.layers[10].temperature, 0.0, 1e-15);
}

// The three criteria (BoundaryRule::criterion) on hand-made profiles of 20 layers, where each one's
// answer is known: what each calls solid-like, and that a wrong rule would fail.

BoundaryRule rule(BoundaryCriterion c) { return {0.05, 0.0, c}; }

/// A no-slip Bagnold profile, v = 1 - (1 - z/H)^1.5 at the layers' centres.
std::vector<double> bagnold() {
    std::vector<double> v(20);
    for (int k = 0; k < 20; ++k) v[static_cast<std::size_t>(k)] = 1.0 - std::pow(1.0 - (k + 0.5) / 20.0, 1.5);
    return v;
}

TEST(SolidFluidBoundaryCriteria, ABagnoldProfileIsNoPlugByShearRateNorMuchOfOneByPlugVelocity) {
    // neighbourRatio's floor: the layers whose velocity steps less than 5 % of the one below, the
    // top 6 of 20 (0.30).
    EXPECT_DOUBLE_EQ(findRegions(bagnold(), grid, rule(BoundaryCriterion::neighbourRatio)).solidFraction, 0.30);
    // plugVelocity: within 5 % of the plug's running mean from the surface: v >= 0.95 or so, the
    // top 3 (1 - (1 - z/H)^1.5 >= 0.95 for z/H >= 0.864, and the mean falls as layers join).
    auto const plug = findRegions(bagnold(), grid, rule(BoundaryCriterion::plugVelocity));
    EXPECT_EQ(plug.firstSolidLayer, 17);
    EXPECT_DOUBLE_EQ(plug.solidFraction, 0.15);
    // shearRate: the rate 1.5 (1 - z/H)^0.5 / H is zero only at the surface; the top layer's step
    // is 0.23 of the base's, beyond 5 %: no solid-like layer at all.
    auto const shear = findRegions(bagnold(), grid, rule(BoundaryCriterion::shearRate));
    EXPECT_EQ(shear.firstSolidLayer, 20);
    EXPECT_DOUBLE_EQ(shear.solidFraction, 0.0);
    EXPECT_DOUBLE_EQ(shear.boundaryZ, 20.0);  // the boundary is the free surface
}

TEST(SolidFluidBoundaryCriteria, AUniformShearHasNoPlugByShearRate) {
    std::vector<double> v(20);
    for (int k = 0; k < 20; ++k) v[static_cast<std::size_t>(k)] = 0.1 * (k + 0.5);
    EXPECT_DOUBLE_EQ(findRegions(v, grid, rule(BoundaryCriterion::shearRate)).solidFraction, 0.0);
    // The two velocity rules keep the top layer only: 18.5 is 5.1 % below 19.5.
    EXPECT_DOUBLE_EQ(findRegions(v, grid, rule(BoundaryCriterion::plugVelocity)).solidFraction, 0.05);
    EXPECT_DOUBLE_EQ(findRegions(v, grid, rule(BoundaryCriterion::neighbourRatio)).solidFraction, 0.05);
}

TEST(SolidFluidBoundaryCriteria, APlugOverShearIsThePlugToWithinOneLayerByEach) {
    // The plug is layers 6..19 (plugOverShear(6)).
    EXPECT_EQ(findRegions(plugOverShear(6), grid, rule(BoundaryCriterion::neighbourRatio)).firstSolidLayer, 6);
    EXPECT_EQ(findRegions(plugOverShear(6), grid, rule(BoundaryCriterion::plugVelocity)).firstSolidLayer, 6);
    // The plug's lowest layer sees half the step below it (a centred difference): one layer up.
    EXPECT_EQ(findRegions(plugOverShear(6), grid, rule(BoundaryCriterion::shearRate)).firstSolidLayer, 7);
}

TEST(SolidFluidBoundaryCriteria, APlugOverACreepingLayerIsThePlugNotTheCreep) {
    // Layers 0..4 creep at 1e-3 (a near-rigid bottom), 5..9 shear up to the plug, 10..19 the plug
    // at 1: the criteria grow down from the surface and stop at the shear zone, not at the creep.
    std::vector<double> v(20, 1.0);
    for (int k = 0; k < 5; ++k) v[static_cast<std::size_t>(k)] = 1e-3;
    for (int k = 5; k < 10; ++k) v[static_cast<std::size_t>(k)] = 1e-3 + (k - 4) * (1.0 - 1e-3) / 6.0;
    EXPECT_EQ(findRegions(v, grid, rule(BoundaryCriterion::plugVelocity)).firstSolidLayer, 10);
    EXPECT_EQ(findRegions(v, grid, rule(BoundaryCriterion::shearRate)).firstSolidLayer, 11);
    EXPECT_EQ(findRegions(v, grid, rule(BoundaryCriterion::neighbourRatio)).firstSolidLayer, 10);
}

TEST(SolidFluidBoundaryCriteria, ABedAtRestIsSolidLikeThroughTheFloor) {
    // Noise about zero: every rule keeps it solid with a velocity floor above the noise.
    std::vector<double> v(20);
    for (int k = 0; k < 20; ++k) v[static_cast<std::size_t>(k)] = 1e-6 * ((k * 7) % 5 - 2);
    for (auto const c : {BoundaryCriterion::neighbourRatio, BoundaryCriterion::plugVelocity, BoundaryCriterion::shearRate}) {
        EXPECT_DOUBLE_EQ(findRegions(v, grid, {0.05, 1e-3, c}).solidFraction, 1.0) << criterionName(c);
    }
}

TEST(SolidFluidBoundaryCriteria, NamesReadBack) {
    for (auto const c : {BoundaryCriterion::neighbourRatio, BoundaryCriterion::plugVelocity, BoundaryCriterion::shearRate}) {
        EXPECT_EQ(criterionNamed(criterionName(c)), c);
    }
    EXPECT_FALSE(criterionNamed("plug").has_value());
}

}  // namespace
