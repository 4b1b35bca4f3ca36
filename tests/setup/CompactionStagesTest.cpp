// The two compaction stages of packGenerator on hand-made wall readings: a stage ends only when
// the walls hold, every wall is within the tolerance and the grains are quiet for that stress.

#include "dem/setup/CompactionStages.hpp"

#include <gtest/gtest.h>

namespace {

using dem::setup::CompactionStages;
using Action = CompactionStages::Action;

dem::setup::CompactionTargets const targets{10000.0, 1000.0, 0.02, 1e-6};

TEST(CompactionStages, StageOneEndsWhenTheWallsHoldTheCompactionStressQuietly) {
    CompactionStages stages(targets);
    EXPECT_EQ(stages.stage(), 1);
    EXPECT_EQ(stages.stageTarget(), 10000.0);
    Eigen::Vector3d const atTarget(10100.0, 9900.0, 10000.0);
    EXPECT_EQ(stages.check(atTarget, 10000.0, false, 1e-7), Action::goOn);                             // a wall still travels
    EXPECT_EQ(stages.check(Eigen::Vector3d(10300.0, 10000.0, 10000.0), 10000.0, true, 1e-7), Action::goOn);  // 3 % off
    // The kinetic energy allowed scales with the stress: 1e-5 at ten times the confining stress.
    EXPECT_EQ(stages.check(atTarget, 10000.0, true, 2e-5), Action::goOn);
    EXPECT_EQ(stages.check(atTarget, 10000.0, true, 0.9e-5), Action::unload);
    EXPECT_EQ(stages.stage(), 2);
    EXPECT_EQ(stages.stageTarget(), 1000.0);
}

TEST(CompactionStages, StageTwoEndsOnlyAtTheConfiningStressNotOnTheRamp) {
    CompactionStages stages(targets);
    ASSERT_EQ(stages.check(Eigen::Vector3d::Constant(10000.0), 10000.0, true, 0.0), Action::unload);
    // Quiet and on target, but the target is still ramping down: go on.
    EXPECT_EQ(stages.check(Eigen::Vector3d::Constant(5000.0), 5000.0, true, 0.0), Action::goOn);
    EXPECT_EQ(stages.check(Eigen::Vector3d(1000.0, 1010.0, 985.0), 1000.0, true, 2e-6), Action::goOn);
    EXPECT_EQ(stages.check(Eigen::Vector3d(1000.0, 1010.0, 985.0), 1000.0, true, 0.5e-6), Action::done);
}

TEST(CompactionStages, NoStageOneWhenTheCompactionStressIsNotAboveTheConfiningStress) {
    CompactionStages stages({1000.0, 1000.0, 0.02, 1e-6});
    EXPECT_EQ(stages.stage(), 2);
    EXPECT_EQ(stages.check(Eigen::Vector3d::Constant(1000.0), 1000.0, true, 0.0), Action::done);
}

}  // namespace
