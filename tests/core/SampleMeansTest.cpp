// The sample's means (libs/core SampleMeans): number means over the mobile grains, the same to the
// last bit whatever order the grains are stored in (a restart from a spatially sorted frame must
// find the same kappa = sigma_c <d>).
#include "dem/core/SampleMeans.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

namespace {

dem::ParticleArrays grains(int n) {
    dem::ParticleArrays p;
    p.resize(n);
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> radius(4e-4, 8e-4);
    for (int i = 0; i < n; ++i) {
        p.radius[i] = radius(random);
        p.id[static_cast<std::size_t>(i)] = static_cast<dem::GrainId>(i);
        p.position.col(i).setZero();
    }
    p.setDensity(2600.0);
    return p;
}

TEST(SampleMeans, NumberMeansOverTheMobileGrainsOnly) {
    dem::ParticleArrays p;
    p.resize(3);
    p.radius << 1e-3, 2e-3, 5e-3;
    for (int i = 0; i < 3; ++i) p.id[static_cast<std::size_t>(i)] = static_cast<dem::GrainId>(i);
    p.setDensity(1000.0);
    p.fixed[2] = 1;  // not counted
    auto const m = dem::sampleMeans(p);
    EXPECT_EQ(m.mobileGrains, 2);
    EXPECT_DOUBLE_EQ(m.meanDiameter, 3e-3);
    EXPECT_DOUBLE_EQ(m.meanMass, 0.5 * (p.mass[0] + p.mass[1]));
    p.fixed[0] = p.fixed[1] = 1;
    EXPECT_THROW(dem::sampleMeans(p), std::invalid_argument);
}

TEST(SampleMeans, AnyStorageOrderGivesTheSameBits) {
    auto p = grains(5000);
    auto const reference = dem::sampleMeans(p);
    std::vector<dem::Index> order(5000);
    std::iota(order.begin(), order.end(), dem::Index{0});
    std::mt19937_64 random(11);
    bool differs = false;  // the plain sum in storage order does change with the order
    for (int trial = 0; trial < 5; ++trial) {
        std::shuffle(order.begin(), order.end(), random);
        auto q = p;
        q.reorder(order);
        auto const m = dem::sampleMeans(q);
        EXPECT_EQ(m.meanDiameter, reference.meanDiameter);
        EXPECT_EQ(m.meanMass, reference.meanMass);
        double plain = 0.0;
        for (dem::Index i = 0; i < q.size(); ++i) plain += 2.0 * q.radius[i];
        double direct = 0.0;
        for (dem::Index i = 0; i < p.size(); ++i) direct += 2.0 * p.radius[i];
        differs = differs || plain != direct;
    }
    EXPECT_TRUE(differs) << "the test's orders never changed a plain sum: it would not catch an order-dependent mean";
}

}  // namespace
