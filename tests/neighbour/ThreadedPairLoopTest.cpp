// The pair loop cut into row blocks (one per thread, VerletList::setThreads): the forces, torques
// and pair states agree with the single pass to round-off, and two evaluations with the same
// blocks agree bit for bit (the reduction order is fixed, whatever the thread timing). Also a
// grain sort (VerletList::sortAndBuild) keeps every grain's id, radius and state.

#include "dem/contact/Laws.hpp"
#include "dem/neighbour/PairLoop.hpp"
#include "dem/neighbour/VerletList.hpp"

#include "LatticeScene.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

using namespace dem;

contact::WetContact paperLaw() {
    contact::WetContact law{};
    law.normal = {1e6, 0.5};
    law.tangential = {8e5, 0.5, 0.4};
    law.cohesion.kappa = 117.52 * 1.0667e-3;
    law.cohesion.bridgeVolume = 1.214e-12;
    law.cohesion.ruptureDistance = contact::RichefeuCapillary::ruptureDistanceOf(1.214e-12, 0.0);
    law.viscous = {0.2, 1.0667e-6};
    return law;
}

void makeScene(ParticleArrays& p, Box& box) { test::latticeScene(p, box); }

struct Result {
    Eigen::Matrix3Xd force, torque;
    std::vector<contact::PairState> states;
};

Result evaluate(int threads, int evaluations) {
    ParticleArrays p;
    Box box;
    makeScene(p, box);
    auto const law = paperLaw();
    neighbour::VerletList list(law.reach(), 0.05e-3);
    list.setThreads(threads);
    list.build(p, box);
    EXPECT_EQ(list.threadCount(), threads);
    for (int e = 0; e < evaluations; ++e) {
        p.clearForces();
        neighbour::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, 1.2e-7);
    }
    return {p.force, p.torque, list.states()};
}

TEST(ThreadedPairLoop, BlocksAgreeWithOnePassToRoundOffAndWithThemselvesBitForBit) {
    Result const one = evaluate(1, 3);
    for (int threads : {2, 3}) {
        Result const a = evaluate(threads, 3), b = evaluate(threads, 3);
        EXPECT_EQ(a.force, b.force) << threads << " blocks: run to run";
        EXPECT_EQ(a.torque, b.torque) << threads << " blocks: run to run";
        double const scale = one.force.cwiseAbs().maxCoeff(), turn = one.torque.cwiseAbs().maxCoeff();
        EXPECT_GT(scale, 0.0);
        EXPECT_LE((a.force - one.force).cwiseAbs().maxCoeff(), 1e-12 * scale) << threads << " blocks";
        EXPECT_LE((a.torque - one.torque).cwiseAbs().maxCoeff(), 1e-12 * turn) << threads << " blocks";
        ASSERT_EQ(a.states.size(), one.states.size());
        for (std::size_t k = 0; k < a.states.size(); ++k) {
            EXPECT_EQ(a.states[k].bridge, one.states[k].bridge);
            EXPECT_EQ(a.states[k].contact, one.states[k].contact);
            EXPECT_LE((a.states[k].tangentialSpring - one.states[k].tangentialSpring).norm(), 1e-20);
        }
    }
}

TEST(ThreadedPairLoop, SortInSpaceKeepsEveryGrainAndItsPairs) {
    ParticleArrays p;
    Box box;
    makeScene(p, box);
    auto const law = paperLaw();
    neighbour::VerletList list(law.reach(), 0.05e-3);
    list.build(p, box);
    p.clearForces();
    neighbour::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, 1.2e-7);
    ParticleArrays const before = p;
    auto const active = neighbour::activePairs(list, p, nullptr).size();
    std::vector<Index> order;
    list.sortAndBuild(p, box, order);
    ASSERT_EQ(static_cast<Index>(order.size()), p.size());
    for (Index k = 0; k < p.size(); ++k) {
        EXPECT_EQ(p.id[static_cast<std::size_t>(k)], before.id[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])]);
        EXPECT_EQ(p.position.col(k), before.position.col(order[static_cast<std::size_t>(k)]));
        EXPECT_EQ(p.radius[k], before.radius[order[static_cast<std::size_t>(k)]]);
    }
    EXPECT_EQ(neighbour::activePairs(list, p, nullptr).size(), active);
    // Sorting again changes nothing: the order is a function of the positions and ids.
    std::vector<Index> again;
    list.sortAndBuild(p, box, again);
    for (Index k = 0; k < p.size(); ++k) EXPECT_EQ(again[static_cast<std::size_t>(k)], k);
}

}  // namespace
