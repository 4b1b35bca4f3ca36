// Forces do not depend on the order of the grains in memory (docs/developer/testing.md,
// "Oracles and invariances"): a random wet configuration with many contacts and bridges, in a periodic box, gives
// the same force and torque on every grain id, to 1e-12 relative, in two orderings; also when the
// contact history (springs, bridges) is carried from one ordering to the other by a rebuild.

#include "dem/contact/Laws.hpp"
#include "dem/pairloop/PairLoop.hpp"
#include "dem/neighbour/VerletList.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace {

using namespace dem;
using neighbour::VerletList;
using Eigen::Vector3d;

constexpr double dt = 1.2e-7;     // docs/physics.md 1 (Table 1)
constexpr double skin = 0.05e-3;  // docs/physics.md 7.3 item 4

contact::WetContact paperLaw() {
    // Table 1 (docs/physics.md 1) with the defaults of docs/physics.md "Decisions".
    contact::WetContact law{};
    law.normal = {1e6, 0.5};
    law.tangential = {8e5, 0.5, 0.4};
    law.cohesion.kappa = 117.52 * 1.0667e-3;
    law.cohesion.bridgeVolume = 1.214e-12;
    law.cohesion.ruptureDistance = contact::RichefeuCapillary::ruptureDistanceOf(1.214e-12, 0.0);
    law.viscous = {0.2, 1.0667e-6};
    return law;
}

struct Configuration {
    ParticleArrays particles;
    Box box;
    ContactArrays history;
};

/// A jittered 7 x 6 x 5 lattice of grains of radius 0.55-0.65 mm at spacing 1.2 mm, periodic in x
/// and y: gaps between lattice neighbours from about -0.1 to +0.15 mm, so that contacts (sticking
/// and sliding), bridged pairs apart, unbridged pairs within d_rupt and pairs beyond reach all occur.
/// A quarter of the bottom layer is fixed. History: bridges on 70 % of the pairs within d_rupt and
/// random springs (some beyond the Coulomb cap) on the overlapping ones, written half of the time
/// from the higher id.
Configuration randomWetConfiguration(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> jitter(0.0, 0.04e-3);
    int const nx = 7, ny = 6, nz = 5;
    double const spacing = 1.2e-3;
    Configuration c;
    c.box.periodX = nx * spacing;
    c.box.periodY = ny * spacing;
    auto& p = c.particles;
    p.resize(nx * ny * nz);
    Index i = 0;
    for (int z = 0; z < nz; ++z) {
        for (int y = 0; y < ny; ++y) {
            for (int x = 0; x < nx; ++x, ++i) {
                p.id[static_cast<std::size_t>(i)] = 1000 + 13 * i;
                p.radius[i] = 0.55e-3 + 0.1e-3 * u(rng);
                Vector3d const r(spacing * x + jitter(rng), spacing * y + jitter(rng), spacing * (z + 1) + jitter(rng));
                p.position.col(i) = c.box.wrap(r);
                p.velocity.col(i) = 0.1 * Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
                p.angularVelocity.col(i) = 200.0 * Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
                p.fixed[static_cast<std::size_t>(i)] = (z == 0 && u(rng) < 0.25) ? 1 : 0;
            }
        }
    }
    p.setDensity(2600.0);
    for (Index k = 0; k < p.size(); ++k) {
        if (p.fixed[static_cast<std::size_t>(k)] != 0) {
            p.velocity.col(k).setZero();
            p.angularVelocity.col(k).setZero();
        }
    }

    auto const law = paperLaw();
    VerletList probe(law.reach(), skin);
    probe.build(p, c.box);
    std::vector<std::array<GrainId, 2>> ids;
    std::vector<Vector3d> springs;
    std::vector<std::uint8_t> bridges;
    for (Index a = 0; a < p.size(); ++a) {
        for (auto k = probe.offsets()[static_cast<std::size_t>(a)]; k < probe.offsets()[static_cast<std::size_t>(a) + 1]; ++k) {
            Index const b = probe.neighbours()[static_cast<std::size_t>(k)];
            Vector3d const separation = c.box.minimumImage(p.position.col(a) - p.position.col(b));
            double const gap = separation.norm() - p.radius[a] - p.radius[b];
            if (gap > law.reach()) continue;
            bool const bridged = u(rng) < 0.7;
            Vector3d spring = Vector3d::Zero();
            if (gap < 0.0) {
                Vector3d const n = separation.normalized();
                Vector3d const t = Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).cross(n).normalized();
                double const cap = 0.4 * 1e6 * -gap / 8e5;  // mu kn h / kt: beyond it the pair slides
                spring = 2.0 * cap * u(rng) * t;
            }
            if (!bridged && gap >= 0.0) continue;
            bool const reversed = u(rng) < 0.5;
            GrainId const idA = p.id[static_cast<std::size_t>(a)], idB = p.id[static_cast<std::size_t>(b)];
            ids.push_back(reversed ? std::array<GrainId, 2>{idB, idA} : std::array<GrainId, 2>{idA, idB});
            springs.push_back(reversed ? Vector3d(-spring) : spring);  // seen from ids[0]
            bridges.push_back(bridged ? 1 : 0);
        }
    }
    c.history.resize(static_cast<Index>(ids.size()));
    for (std::size_t k = 0; k < ids.size(); ++k) {
        c.history.ids[k] = ids[k];
        c.history.tangentialSpring.col(static_cast<Index>(k)) = springs[k];
        c.history.bridge[k] = bridges[k];
    }
    return c;
}

std::vector<Index> shuffled(Index n, std::mt19937& rng) {
    std::vector<Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), Index{0});
    std::shuffle(order.begin(), order.end(), rng);
    return order;
}

void evaluate(contact::WetContact const& law, VerletList& list, ParticleArrays& p, Box const& box) {
    p.clearForces();
    pairloop::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, dt);
}

/// Forces and torques per grain id agree to 1e-12 of the largest.
void expectSameForcesById(ParticleArrays const& a, ParticleArrays const& b, char const* when) {
    double const forceScale = a.force.colwise().norm().maxCoeff();
    double const torqueScale = a.torque.colwise().norm().maxCoeff();
    ASSERT_GT(forceScale, 0.0);
    ASSERT_GT(torqueScale, 0.0);
    double worstForce = 0.0, worstTorque = 0.0;
    for (Index i = 0; i < a.size(); ++i) {
        Index const j = b.indexOf(a.id[static_cast<std::size_t>(i)]);
        worstForce = std::max(worstForce, (a.force.col(i) - b.force.col(j)).norm() / forceScale);
        worstTorque = std::max(worstTorque, (a.torque.col(i) - b.torque.col(j)).norm() / torqueScale);
    }
    std::printf("[ measured ] %s: worst force difference %.2e, worst torque difference %.2e (of the largest)\n", when,
                worstForce, worstTorque);
    EXPECT_LE(worstForce, 1e-12) << when;
    EXPECT_LE(worstTorque, 1e-12) << when;
}

TEST(ReorderInvariance, SameForcesPerGrainInTwoOrderings) {
    std::mt19937 rng(424242);
    auto const law = paperLaw();
    auto c = randomWetConfiguration(rng);
    ASSERT_GT(c.history.size(), 100);
    auto& a = c.particles;
    ParticleArrays b = a;
    b.reorder(shuffled(b.size(), rng));

    VerletList listA(law.reach(), skin), listB(law.reach(), skin);
    listA.seedHistory(c.history);
    listA.build(a, c.box);
    listB.seedHistory(c.history);
    listB.build(b, c.box);
    evaluate(law, listA, a, c.box);
    evaluate(law, listB, b, c.box);
    std::printf("[ measured ] configuration: %zu listed pairs, %zu contacts, %zu bridges\n", listA.pairCount(),
                listA.contactCount(), listA.bridgeCount());
    EXPECT_GT(listA.contactCount(), 50u);
    EXPECT_GT(listA.bridgeCount(), listA.contactCount() / 2);
    EXPECT_EQ(listA.contactCount(), listB.contactCount());
    EXPECT_EQ(listA.bridgeCount(), listB.bridgeCount());
    expectSameForcesById(a, b, "two orderings, seeded history");
}

TEST(ReorderInvariance, HistoryCarriedAcrossAReorderGivesTheSameForces) {
    // Ordering A evaluated twice, against A evaluated once, reordered, rebuilt (history carried by
    // grain id) and evaluated again.
    std::mt19937 rng(99);
    auto const law = paperLaw();
    auto c = randomWetConfiguration(rng);
    auto& a = c.particles;
    VerletList listA(law.reach(), skin);
    listA.seedHistory(c.history);
    listA.build(a, c.box);
    evaluate(law, listA, a, c.box);
    ParticleArrays b = a;
    evaluate(law, listA, a, c.box);  // second evaluation, same list

    VerletList listB(law.reach(), skin);
    listB.seedHistory(c.history);
    listB.build(b, c.box);
    evaluate(law, listB, b, c.box);  // first evaluation (same state as A's first)
    b.reorder(shuffled(b.size(), rng));
    listB.build(b, c.box);           // carries springs and bridges over by id
    evaluate(law, listB, b, c.box);  // second evaluation
    expectSameForcesById(a, b, "history carried across a reorder");
}

}  // namespace
