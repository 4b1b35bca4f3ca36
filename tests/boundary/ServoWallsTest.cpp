// The servo walls of packGenerator's compaction (libs/boundary/ServoWalls.hpp) and the background
// drag, on hand-made cases whose answers follow from the formulas: wall contact forces and stresses,
// the dead band with its restart band, the integral term, and the unloading ramp.
#include "dem/boundary/BackgroundDrag.hpp"
#include "dem/boundary/ServoWalls.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using dem::boundary::ServoWalls;

ServoWalls cube(double side) {
    ServoWalls w;
    w.lower.setZero();
    w.upper = Eigen::Vector3d::Constant(side);
    w.stiffness = 1e6;
    w.damping = 0.0;
    w.targetStress = 1000.0;
    w.maxSpeed = 10.0;
    w.responseTime = 1e-5;
    return w;
}

dem::ParticleArrays oneGrain(Eigen::Vector3d const& at, double radius) {
    dem::ParticleArrays p;
    p.resize(1);
    p.position.col(0) = at;
    p.radius[0] = radius;
    p.setDensity(2600.0);
    p.force.setZero();
    return p;
}

/// Make every axis read `stress` this step: one grain's worth of force on each wall.
void setStress(ServoWalls& w, double stress) {
    for (int a = 0; a < 3; ++a) {
        w.wallForce[static_cast<std::size_t>(2 * a)] = stress * w.area(a);
        w.wallForce[static_cast<std::size_t>(2 * a + 1)] = stress * w.area(a);
        w.wallContacts[static_cast<std::size_t>(2 * a)] = 1;
        w.wallContacts[static_cast<std::size_t>(2 * a + 1)] = 1;
    }
}

TEST(ServoWalls, WallContactIsTheNormalSpringAndItsStressTheMeanOverTwoWalls) {
    ServoWalls w = cube(0.01);
    double const r = 5e-4, h = 2e-7;
    auto p = oneGrain(Eigen::Vector3d(r - h, 0.005, 0.005), r);  // into the x- wall by h
    Eigen::Matrix3Xd const v = Eigen::Matrix3Xd::Zero(3, 1);
    w.apply(p, v, 1e-7);
    double const overlap = r - p.position(0, 0);  // h, to the rounding of r - h
    EXPECT_DOUBLE_EQ(p.force(0, 0), 1e6 * overlap);
    EXPECT_NEAR(overlap, h, 1e-12 * r);
    EXPECT_EQ(p.force(1, 0), 0.0);
    EXPECT_DOUBLE_EQ(w.wallForce[0], 1e6 * overlap);
    EXPECT_EQ(w.wallContacts[0], 1);
    EXPECT_EQ(w.wallContacts[1], 0);
    EXPECT_DOUBLE_EQ(w.stress(0), 0.5 * 1e6 * overlap / (0.01 * 0.01));
}

TEST(ServoWalls, BackgroundDragIsMinusMassVelocityOverItsTimeAndSkipsFixedGrains) {
    auto p = oneGrain(Eigen::Vector3d(0.005, 0.005, 0.005), 5e-4);
    Eigen::Matrix3Xd v(3, 1);
    v.col(0) = Eigen::Vector3d(0.1, -0.2, 0.3);
    dem::boundary::applyBackgroundDrag(p, v, 1e-4);
    EXPECT_NEAR((p.force.col(0) + p.mass[0] / 1e-4 * v.col(0)).norm(), 0.0, 1e-15);
    p.force.setZero();
    p.fixed[0] = 1;
    dem::boundary::applyBackgroundDrag(p, v, 1e-4);
    EXPECT_EQ(p.force.col(0).norm(), 0.0);
    p.fixed[0] = 0;
    dem::boundary::applyBackgroundDrag(p, v, 0.0);  // 0: no drag
    EXPECT_EQ(p.force.col(0).norm(), 0.0);
}

TEST(ServoWalls, ProportionalSpeedRemovesTheErrorInOneResponseTimeAtTheContactModulus) {
    ServoWalls w = cube(0.01);
    setStress(w, 800.0);
    w.move(w.responseTime);  // dt = T: the smoothed stress is this step's
    double const modulus = 1.0 * w.stiffness * 0.01 / (0.01 * 0.01);  // one contact per wall: N k L / A
    double const expected = 0.5 * 0.01 * (1000.0 - 800.0) / (modulus * w.responseTime);
    EXPECT_NEAR(w.speed[0], expected, 1e-12 * expected);
    EXPECT_NEAR(w.lower[0], expected * w.responseTime, 1e-15);
}

TEST(ServoWalls, DeadBandStopsTheWallsAndOnlyTheWiderRestartBandStartsThemAgain) {
    ServoWalls w = cube(0.01);
    w.deadband = 0.05;
    w.restartBand = 0.10;
    double const dt = w.responseTime;
    setStress(w, 930.0);  // 7 % under: outside the dead band, walls move
    w.move(dt);
    EXPECT_GT(w.speed[0], 0.0);
    setStress(w, 970.0);  // 3 %: inside, they stop
    w.move(dt);
    EXPECT_EQ(w.speed[0], 0.0);
    setStress(w, 930.0);  // 7 % again: still within the restart band, they stay
    w.move(dt);
    EXPECT_EQ(w.speed[0], 0.0);
    setStress(w, 880.0);  // 12 %: beyond it, they move again
    w.move(dt);
    EXPECT_GT(w.speed[0], 0.0);
    // Without a restart band the dead band alone decides.
    ServoWalls plain = cube(0.01);
    plain.deadband = 0.05;
    setStress(plain, 970.0);
    plain.move(dt);
    EXPECT_EQ(plain.speed[0], 0.0);
    setStress(plain, 930.0);
    plain.move(dt);
    EXPECT_GT(plain.speed[0], 0.0);
}

TEST(ServoWalls, IntegralTermGrowsTheSpeedOfAPersistentErrorLinearly) {
    ServoWalls w = cube(0.01);
    w.integralTime = 10.0 * w.responseTime;
    ServoWalls p = cube(0.01);  // proportional only
    // Steps of T/10, fewer than ten: no modulus measurement yet (the contact modulus is used), and
    // the smoothed stress starts at the stress it is fed.
    double const dt = 0.1 * w.responseTime;
    w.smoothedStress.setConstant(900.0);
    p.smoothedStress.setConstant(900.0);
    int const steps = 5;
    for (int k = 0; k < steps; ++k) {
        // A packing that creeps: the same stress whatever the walls do.
        setStress(w, 900.0);
        setStress(p, 900.0);
        w.move(dt);
        p.move(dt);
    }
    double const modulus = w.stiffness * 0.01 / (0.01 * 0.01);
    double const gain = 0.5 * 0.01 / (modulus * w.responseTime);
    // After n steps the integral holds (n - 1) dt e (it is added after the speed is set).
    double const e = 100.0;
    EXPECT_NEAR(p.speed[0], gain * e, 1e-5 * gain * e);  // the walls moved a little: L and A changed
    double const expected = gain * (e + (steps - 1) * dt * e / w.integralTime);
    EXPECT_NEAR(w.speed[0], expected, 1e-5 * expected);
    EXPECT_GT(w.speed[0], p.speed[0]);
}

TEST(ServoWalls, UnloadingRampFallsGeometricallyToItsTargetAndStops) {
    ServoWalls w = cube(0.01);
    w.targetStress = 1e6;
    double const duration = 1e-3, dt = 1e-6;
    w.unloadTo(1e3, duration);
    setStress(w, 1e6);
    for (int k = 0; k < 500; ++k) w.move(dt);  // half the duration
    EXPECT_NEAR(w.targetStress, std::sqrt(1e6 * 1e3), 1e-6 * std::sqrt(1e9));
    for (int k = 0; k < 600; ++k) w.move(dt);  // past the end
    EXPECT_EQ(w.targetStress, 1e3);
    // Zero duration: at once.
    ServoWalls at = cube(0.01);
    at.targetStress = 1e6;
    at.unloadTo(1e3, 0.0);
    EXPECT_EQ(at.targetStress, 1e3);
}

}  // namespace
