// The fused integrator passes (VelocityVerlet::beginStep, endStep) on blocks of grains, as the
// threads of TimeLoop run them: any cut gives the bits of one whole pass, and the fused passes
// give the bits of the separate ones (firstHalf, wrap, dampingVelocities, secondHalf).

#include "dem/core/Box.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/integrate/VelocityVerlet.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace {

using namespace dem;

ParticleArrays randomGrains(Index n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleArrays p;
    p.resize(n);
    for (Index i = 0; i < n; ++i) {
        // Some grains just outside the periodic box, so that the wrap is exercised.
        p.position.col(i) = Eigen::Vector3d(0.011 * u(rng) + 0.005, 0.011 * u(rng) + 0.005, 0.01 + 0.005 * u(rng));
        p.velocity.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
        p.angularVelocity.col(i) = 100.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        p.force.col(i) = 1e-5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        p.torque.col(i) = 1e-9 * Eigen::Vector3d(u(rng), u(rng), u(rng));
        p.radius[i] = 5e-4 * (1.5 + 0.5 * u(rng));
        p.fixed[static_cast<std::size_t>(i)] = (i % 7 == 3) ? 1 : 0;
        p.id[static_cast<std::size_t>(i)] = i + 1;
    }
    p.setDensity(2600.0);
    return p;
}

/// The 1 cm periodic box of randomGrains, gravity at an angle, the paper's time step.
Box periodicBox() {
    Box box;
    box.periodX = box.periodY = 0.01;
    return box;
}
Eigen::Vector3d const tiltedGravity(4.1, 0.0, -8.9);
constexpr double stepLength = 1.2e-7;
constexpr auto dampingModes = {integrate::DampingVelocity::predicted, integrate::DampingVelocity::lagged};

void expectSame(ParticleArrays const& a, ParticleArrays const& b, char const* what) {
    EXPECT_EQ(a.position, b.position) << what;
    EXPECT_EQ(a.velocity, b.velocity) << what;
    EXPECT_EQ(a.angularVelocity, b.angularVelocity) << what;
    EXPECT_EQ(a.force, b.force) << what;
    EXPECT_EQ(a.torque, b.torque) << what;
}

TEST(VelocityVerletBlocks, AnyCutGivesTheBitsOfOneWholePass) {
    Index const n = 101;
    Box const box = periodicBox();
    Eigen::Vector3d const& g = tiltedGravity;
    double const dt = stepLength;
    for (auto mode : dampingModes) {
        integrate::VelocityVerlet vv;
        vv.dampingVelocity = mode;
        ParticleArrays whole = randomGrains(n, 7);
        ParticleArrays const start = whole;
        Eigen::Matrix3Xd vWhole(3, n), wWhole(3, n);
        vv.beginStep(whole, dt, box, vWhole, wWhole);
        ParticleArrays afterBegin = whole;
        whole.force = start.force;  // forces of "this step" for the second pass
        whole.torque = start.torque;
        vv.endStep(whole, dt, g);
        for (Index cut : {Index{1}, Index{37}, Index{50}, Index{100}}) {
            ParticleArrays blocks = start;
            Eigen::Matrix3Xd v(3, n), w(3, n);
            vv.beginStep(blocks, dt, box, v, w, cut, n);  // later block first: order does not matter
            vv.beginStep(blocks, dt, box, v, w, 0, cut);
            expectSame(blocks, afterBegin, "beginStep");
            if (mode == integrate::DampingVelocity::predicted) {
                EXPECT_EQ(v, vWhole);
                EXPECT_EQ(w, wWhole);
            }
            blocks.force = start.force;
            blocks.torque = start.torque;
            vv.endStep(blocks, dt, g, 0, cut);
            vv.endStep(blocks, dt, g, cut, n);
            expectSame(blocks, whole, "endStep");
        }
    }
}

TEST(VelocityVerletBlocks, FusedPassesAreTheSeparateOnes) {
    Index const n = 64;
    Box box;
    box.periodX = box.periodY = 0.01;
    double const dt = 1.2e-7;
    Eigen::Vector3d const g(0.0, 0.0, -9.81);
    integrate::VelocityVerlet vv;
    ParticleArrays fused = randomGrains(n, 11);
    ParticleArrays separate = fused;
    Eigen::Matrix3Xd v(3, n), w(3, n), vs, ws;
    vv.beginStep(fused, dt, box, v, w);
    vv.firstHalf(separate, dt);
    for (Index i = 0; i < n; ++i) separate.position.col(i) = box.wrap(separate.position.col(i));
    vv.dampingVelocities(separate, dt, vs, ws);
    EXPECT_EQ(v, vs);
    EXPECT_EQ(w, ws);
    EXPECT_EQ(fused.position, separate.position);
    EXPECT_EQ(fused.velocity, separate.velocity);
    EXPECT_TRUE(fused.force.isZero(0.0));
    EXPECT_TRUE(fused.torque.isZero(0.0));
    // A new force, then the last pass against gravity plus secondHalf.
    ParticleArrays const loaded = randomGrains(n, 12);
    fused.force = separate.force = loaded.force;
    fused.torque = separate.torque = loaded.torque;
    vv.endStep(fused, dt, g);
    for (Index i = 0; i < n; ++i) {
        if (separate.fixed[static_cast<std::size_t>(i)] == 0) separate.force.col(i) += separate.mass[i] * g;
    }
    vv.secondHalf(separate, dt);
    EXPECT_EQ(fused.velocity, separate.velocity);
    EXPECT_EQ(fused.angularVelocity, separate.angularVelocity);
}

TEST(VelocityVerletBlocks, FinishingTheLastStepInTheFirstPassIsBothPasses) {
    // beginStep with finishGravity: endStep of the last step and beginStep of the next, grain
    // by grain in one pass (TimeLoop::advanceSteps), the bits of the two passes, on any cut.
    Index const n = 101;
    for (auto mode : dampingModes) {
        integrate::VelocityVerlet vv;
        vv.dampingVelocity = mode;
        ParticleArrays const start = randomGrains(n, 31);
        ParticleArrays twoPasses = start;
        Eigen::Matrix3Xd vTwo(3, n), wTwo(3, n);
        Eigen::Matrix3Xd const reference = start.position;
        vv.endStep(twoPasses, stepLength, tiltedGravity);
        double const largestTwo = vv.beginStep(twoPasses, stepLength, periodicBox(), vTwo, wTwo, 0, -1, reference.data());
        for (Index cut : {Index{0}, Index{37}, Index{100}}) {
            ParticleArrays onePass = start;
            Eigen::Matrix3Xd v(3, n), w(3, n);
            double const a = vv.beginStep(onePass, stepLength, periodicBox(), v, w, cut, n, reference.data(), &tiltedGravity);
            double const b = vv.beginStep(onePass, stepLength, periodicBox(), v, w, 0, cut, reference.data(), &tiltedGravity);
            expectSame(onePass, twoPasses, "finished in the first pass");
            EXPECT_EQ(std::max(a, b), largestTwo);
            if (mode == integrate::DampingVelocity::predicted) {
                EXPECT_EQ(v, vTwo);
                EXPECT_EQ(w, wTwo);
            }
        }
        // And it did finish the step: without finishGravity the velocities differ.
        ParticleArrays unfinished = start;
        Eigen::Matrix3Xd v(3, n), w(3, n);
        vv.beginStep(unfinished, stepLength, periodicBox(), v, w);
        EXPECT_NE(unfinished.velocity, twoPasses.velocity);
    }
}

TEST(VelocityVerletBlocks, EightGrainsAtATimeGiveTheBitsOfOneAtATime) {
    // beginStep takes 8 grains at a time where it can (AVX-512 builds; elsewhere both sides are
    // the scalar loop): against the same pass one grain at a time (ranges of one grain, too short
    // for 8), with and without the last step's end, both damping modes, a periodic and an open
    // box, fixed grains, grains to wrap, and the displacement measured by the nearest image.
    Index const n = 101;
    Box open;
    for (Box const& box : {periodicBox(), open}) {
        for (auto mode : dampingModes) {
            for (bool finish : {false, true}) {
                integrate::VelocityVerlet vv;
                vv.dampingVelocity = mode;
                ParticleArrays const start = randomGrains(n, 41);
                Eigen::Matrix3Xd reference = start.position;
                reference.col(5).x() = 0.0099;  // across the periodic edge from its grain
                reference.col(12).y() = -0.004;
                Eigen::Vector3d const* const g = finish ? &tiltedGravity : nullptr;
                ParticleArrays eights = start, ones = start;
                Eigen::Matrix3Xd v8 = Eigen::Matrix3Xd::Zero(3, n), w8 = v8, v1 = v8, w1 = v8;
                double const largest8 = vv.beginStep(eights, stepLength, box, v8, w8, 0, n, reference.data(), g);
                double largest1 = 0.0;
                for (Index i = 0; i < n; ++i) {
                    largest1 = std::max(largest1, vv.beginStep(ones, stepLength, box, v1, w1, i, i + 1, reference.data(), g));
                }
                expectSame(eights, ones, "eight at a time");
                EXPECT_EQ(v8, v1);
                EXPECT_EQ(w8, w1);
                EXPECT_EQ(largest8, largest1);
                EXPECT_GT(largest8, 0.0);
            }
        }
    }
}

}  // namespace

TEST(VelocityVerletBlocks, TheFirstPassMeasuresTheLargestDisplacement) {
    // beginStep with reference positions returns the largest squared displacement of its grains
    // after the wrap, by the nearest image: checked against Box::minimumImage grain by grain,
    // with references across the periodic edges (a grain that left at x = 0.01 and came back at
    // 0 moved by a little, not by a period). The blocks' largest combine to the whole one.
    Index const n = 101;
    Box box;
    box.periodX = box.periodY = 0.01;
    double const dt = 1e-4;  // long steps: displacements of about 1e-4 m
    integrate::VelocityVerlet vv;
    ParticleArrays p = randomGrains(n, 21);
    for (Index i = 0; i < n; ++i) p.position.col(i) = box.wrap(p.position.col(i));
    Eigen::Matrix3Xd reference = p.position;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-2e-4, 2e-4);
    for (Index i = 0; i < n; i += 3) {
        reference.col(i) = box.wrap(reference.col(i) + Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
    reference.col(10).x() = 0.0099;  // near the edge, against a grain moved across it
    p.position.col(10).x() = 0.00995;
    p.velocity.col(10).x() = 2.0;
    p.fixed[10] = 0;
    ParticleArrays moved = p;
    Eigen::Matrix3Xd v(3, n), w(3, n);
    double const whole = vv.beginStep(moved, dt, box, v, w, 0, n, reference.data());
    double expected = 0.0;
    for (Index i = 0; i < n; ++i) {
        expected = std::max(expected, box.minimumImage(moved.position.col(i) - reference.col(i)).squaredNorm());
    }
    EXPECT_NEAR(moved.position(0, 10), 0.00995 + 2e-4 - 0.01, 1e-15);  // wrapped to the other side
    EXPECT_DOUBLE_EQ(whole, expected);
    EXPECT_GT(whole, 1e-8);
    EXPECT_LT(whole, 2e-7);
    ParticleArrays halves = p;
    double const a = vv.beginStep(halves, dt, box, v, w, 0, 40, reference.data());
    double const b = vv.beginStep(halves, dt, box, v, w, 40, n, reference.data());
    EXPECT_EQ(std::max(a, b), whole);
    expectSame(halves, moved, "with the measurement");
    // Without reference positions, nothing is measured.
    ParticleArrays plain = p;
    EXPECT_EQ(vv.beginStep(plain, dt, box, v, w), 0.0);
    expectSame(plain, moved, "without it");
}
