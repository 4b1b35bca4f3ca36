// The pair loop cut into row blocks (one per thread, VerletList::setThreads): the forces, torques
// and pair states agree with the single pass to round-off, and two evaluations with the same
// blocks agree bit for bit (the reduction order is fixed, whatever the thread timing). Also a
// grain sort (VerletList::sortAndBuild) keeps every grain's id, radius and state.

#include "dem/contact/Laws.hpp"
#include "dem/pairloop/PairLoop.hpp"
#include "dem/neighbour/VerletList.hpp"

#include "LatticeScene.hpp"

#include <gtest/gtest.h>

#include <limits>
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
        pairloop::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, 1.2e-7);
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

/// A pass behind the pair loop (computePairForces' trailing pass, which TimeLoop integrates with)
/// that poisons every grain it gets: NaN position, radius and velocities, so that any later read
/// of it by the loop would spoil the forces.
template <class Law>
void trailingPassGetsFinalGrains(Law const& law, int threads) {
    ParticleArrays p;
    Box box;
    makeScene(p, box);
    neighbour::VerletList list(law.reach(), 0.05e-3);
    list.setThreads(threads);
    list.build(p, box);
    ASSERT_EQ(list.threadCount(), threads);
    // Every listed pair bridged: those within reach and apart go to the wet loop's second batch.
    if constexpr (Law::hasCohesion) {
        for (auto& s : list.states()) s.bridge = 1;
    }
    auto const startStates = list.states();
    p.clearForces();
    pairloop::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, 1.2e-7);
    Result const plain{p.force, p.torque, list.states()};

    list.states() = startStates;
    ParticleArrays q = p;
    q.clearForces();
    Eigen::Matrix3Xd v = q.velocity, w = q.angularVelocity;
    Index const n = q.size();
    std::vector<int> handed(static_cast<std::size_t>(n), 0), slotOf(static_cast<std::size_t>(n), -1);
    Eigen::Matrix3Xd forceAtHandOver = Eigen::Matrix3Xd::Zero(3, n), torqueAtHandOver = Eigen::Matrix3Xd::Zero(3, n);
    double const nan = std::numeric_limits<double>::quiet_NaN();
    int calls = 0;
    auto pass = pairloop::trailingPass([&](int slot, Index begin, Index end) {
#pragma omp atomic
        ++calls;
        for (Index g = begin; g < end; ++g) {
            ++handed[static_cast<std::size_t>(g)];
            slotOf[static_cast<std::size_t>(g)] = slot;
            forceAtHandOver.col(g) = q.force.col(g);
            torqueAtHandOver.col(g) = q.torque.col(g);
            q.position.col(g).setConstant(nan);
            q.radius[g] = nan;
            v.col(g).setConstant(nan);
            w.col(g).setConstant(nan);
        }
    });
    pairloop::computePairForces(law, list, q, box, v, w, 1.2e-7, nullptr, nullptr, pass);
    EXPECT_GT(calls, threads);  // handed on in runs as the loop goes, not all at the end
    for (Index g = 0; g < n; ++g) {
        ASSERT_EQ(handed[static_cast<std::size_t>(g)], 1) << "grain " << g;
        EXPECT_TRUE(slotOf[static_cast<std::size_t>(g)] >= 0 && slotOf[static_cast<std::size_t>(g)] < threads) << "grain " << g;
    }
    // The same bits as without the pass: no grain was read, or given a force, after it was handed on.
    EXPECT_EQ(forceAtHandOver, plain.force);
    EXPECT_EQ(torqueAtHandOver, plain.torque);
    EXPECT_EQ(q.force, plain.force);
    EXPECT_EQ(q.torque, plain.torque);
    ASSERT_EQ(list.states().size(), plain.states.size());
    std::size_t apart = 0;
    for (std::size_t k = 0; k < plain.states.size(); ++k) {
        EXPECT_EQ(list.states()[k].bridge, plain.states[k].bridge);
        EXPECT_EQ(list.states()[k].contact, plain.states[k].contact);
        EXPECT_EQ(list.states()[k].tangentialSpring, plain.states[k].tangentialSpring);
        apart += plain.states[k].bridge != 0 && plain.states[k].contact == 0 ? 1 : 0;
    }
    if constexpr (Law::hasCohesion) {
        EXPECT_GT(apart, 100u);  // the bridged pairs apart took part
    }
}

TEST(ThreadedPairLoop, ATrailingPassGetsEachGrainOnceItsForcesAreFinal) {
    contact::DryContact dry{};
    dry.normal = {1e6, 0.5};
    dry.tangential = {8e5, 0.5, 0.4};
    for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(threads);
        trailingPassGetsFinalGrains(dry, threads);
        trailingPassGetsFinalGrains(paperLaw(), threads);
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
    pairloop::computePairForces(law, list, p, box, p.velocity, p.angularVelocity, 1.2e-7);
    ParticleArrays const before = p;
    auto const active = pairloop::activePairs(list, p, nullptr).size();
    std::vector<Index> order;
    list.sortAndBuild(p, box, order);
    ASSERT_EQ(static_cast<Index>(order.size()), p.size());
    for (Index k = 0; k < p.size(); ++k) {
        EXPECT_EQ(p.id[static_cast<std::size_t>(k)], before.id[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])]);
        EXPECT_EQ(p.position.col(k), before.position.col(order[static_cast<std::size_t>(k)]));
        EXPECT_EQ(p.radius[k], before.radius[order[static_cast<std::size_t>(k)]]);
    }
    EXPECT_EQ(pairloop::activePairs(list, p, nullptr).size(), active);
    // Sorting again changes nothing: the order is a function of the positions and ids.
    std::vector<Index> again;
    list.sortAndBuild(p, box, again);
    for (Index k = 0; k < p.size(); ++k) EXPECT_EQ(again[static_cast<std::size_t>(k)], k);
}

}  // namespace
