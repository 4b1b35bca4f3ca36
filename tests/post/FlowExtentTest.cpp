// Where the flow is (FlowExtent.hpp): the top of the base from the fixed grains, the free surface
// where the packing fraction of a slab one <d> thick falls to half its bulk value, and the
// cross-section (periodic cell, or the grains' extent in an open direction).

#include "Lattice.hpp"

#include "dem/post/CrossSection.hpp"
#include "dem/post/FlowExtent.hpp"

#include <gtest/gtest.h>

namespace {

using namespace dem::post;
using dem::test::periodicCell;
using dem::test::simpleCubic;
using dem::test::simpleCubicPackingFraction;

constexpr double d = 1e-3;  // lattice spacing = grain diameter [m]
constexpr int n = 4;        // 4 x 4 grains per layer

TEST(FlowExtent, TheBaseIsTheMeanTopOfTheFixedGrains) {
    auto p = simpleCubic(n, 3, d);
    EXPECT_NEAR(baseHeight(p, BaseSurface::meanTop), d, 1e-15);     // fixed centres at d/2, radius d/2
    EXPECT_NEAR(baseHeight(p, BaseSurface::highestTop), d, 1e-15);
    // Raise one base grain by 0.32 mm and lower another by 0.16 mm: the mean top moves by
    // (0.32 - 0.16) / 16 mm, the highest top by 0.32 mm.
    p.position(2, 0) += 0.32e-3;
    p.position(2, 1) -= 0.16e-3;
    EXPECT_NEAR(baseHeight(p, BaseSurface::meanTop), d + 0.16e-3 / 16, 1e-15);
    EXPECT_NEAR(baseHeight(p, BaseSurface::highestTop), d + 0.32e-3, 1e-15);
}

TEST(FlowExtent, WithoutFixedGrainsTheBaseIsTheLowestBottom) {
    auto p = simpleCubic(n, 3, d);
    for (auto& f : p.fixed) f = 0;
    p.position(2, 5) = 0.2e-3;  // radius 0.5 mm: bottom at -0.3 mm
    EXPECT_NEAR(baseHeight(p, BaseSurface::meanTop), -0.3e-3, 1e-15);
}

TEST(FlowExtent, TheFreeSurfaceOfALatticeIsTheTopOfItsTopLayer) {
    int const layers = 6;
    auto const p = simpleCubic(n, layers, d);
    double const area = n * d * n * d;
    auto const extent = findFlowExtent(p, area, d);
    EXPECT_NEAR(extent.baseZ, d, 1e-15);
    // A slab of thickness d holds exactly one lattice layer's volume, wherever it lies inside.
    EXPECT_NEAR(extent.bulkPackingFraction, simpleCubicPackingFraction, 1e-12);
    // The slab centred on the top of the top layer holds half of each top sphere: phi_bulk / 2.
    EXPECT_NEAR(extent.surfaceZ, d + layers * d, 1e-9 * d);
    EXPECT_NEAR(extent.height(), layers * d, 1e-9 * d);
}

TEST(FlowExtent, AFewGrainsBouncingAboveDoNotMoveTheSurface) {
    int const layers = 6;
    auto p = simpleCubic(n, layers, d);
    double const area = n * d * n * d;
    double const before = findFlowExtent(p, area, d).surfaceZ;
    // Three grains 2 to 5 d above the surface: a d-slab holding one holds (pi/6 d^3) / (16 d^3),
    // 1/16 of the lattice's, far below half.
    auto const old = p.size();
    p.resize(old + 3);
    for (int k = 0; k < 3; ++k) {
        auto const i = old + k;
        p.id[static_cast<std::size_t>(i)] = 5000 + k;
        p.radius[i] = 0.5 * d;
        p.position.col(i) << (k + 0.5) * d, 1.5 * d, before + (2 + 1.5 * k) * d;
    }
    p.setDensity(2600.0);
    EXPECT_NEAR(findFlowExtent(p, area, d).surfaceZ, before, 1e-9 * d);
    // One grain escaped a kilometre up (a blown-up run) changes nothing and costs nothing.
    p.position(2, old) = 1000.0;
    EXPECT_NEAR(findFlowExtent(p, area, d).surfaceZ, before, 1e-9 * d);
}

TEST(FlowExtent, ThePeriodicCellIsTheCrossSection) {
    auto const p = simpleCubic(n, 2, d);
    auto const s = crossSection(p, periodicCell(n, d));
    EXPECT_FALSE(s.openX);
    EXPECT_DOUBLE_EQ(s.area(), n * d * n * d);
}

TEST(FlowExtent, AnOpenDirectionUsesTheExtentOfTheGrains) {
    auto const p = simpleCubic(n, 2, d);
    auto const s = crossSection(p, dem::Box{0.0, 7 * d});  // x open, y periodic 7 mm
    EXPECT_TRUE(s.openX);
    EXPECT_FALSE(s.openY);
    EXPECT_NEAR(s.lengthX, n * d, 1e-15);  // from the left of the first column to the right of the last
    EXPECT_DOUBLE_EQ(s.lengthY, 7 * d);
}

TEST(FlowExtent, NothingAboveTheBaseIsAnError) {
    auto const p = simpleCubic(n, 0, d);  // the base alone
    EXPECT_THROW(findFlowExtent(p, n * d * n * d, d), std::invalid_argument);
}

}  // namespace
