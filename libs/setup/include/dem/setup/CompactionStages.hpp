#pragma once
/// \file CompactionStages.hpp
/// packGenerator's isotropic compaction in two stages (docs/user/packGenerator.md): the servo walls
/// first press the sample to `compactionStress` (stage 1, skipped when it is not above the
/// confining stress), then unload to `confiningStress` and hold it (stage 2). A stage is done when
/// the walls hold their target (no wall still travelling at its speed limit), every wall's mean
/// stress is within `stressTolerance` of it, and the grains are quiet: the normalised kinetic
/// energy below `kineticEnergyThreshold` scaled by target / confiningStress (the kinetic energy of
/// rearranging grains scales with the stress, v^2 ~ sigma / rho, so stage 1 is as quiet, relative
/// to its stress, as stage 2 must be).

#include <Eigen/Core>

namespace dem::setup {

struct CompactionTargets {
    double compactionStress = 0.0;        ///< stage 1 [Pa]
    double confiningStress = 0.0;         ///< stage 2, the packing's stress [Pa]
    double stressTolerance = 0.02;        ///< relative, per wall
    double kineticEnergyThreshold = 1e-6; ///< normalised KE at confiningStress
};

class CompactionStages {
public:
    enum class Action {
        goOn,    ///< keep compacting
        unload,  ///< stage 1 is done: unload the walls to confiningStress (stage 2 from now)
        done,    ///< stage 2 is done: the packing holds confiningStress, quiet
    };

    explicit CompactionStages(CompactionTargets const& targets)
        : targets_(targets), stage_(targets.compactionStress > targets.confiningStress ? 1 : 2) {}

    /// 1 or 2.
    int stage() const { return stage_; }

    /// The stage's target stress: compactionStress in stage 1, confiningStress in stage 2.
    double stageTarget() const { return stage_ == 1 ? targets_.compactionStress : targets_.confiningStress; }

    /// One check of the walls: their mean stresses over the last interval, the stress they aim at
    /// now (during the unloading ramp it lies between the two targets), whether all of them hold it,
    /// and the grains' normalised kinetic energy.
    Action check(Eigen::Vector3d const& meanStress, double wallTarget, bool holding, double normalizedKE) {
        double const error = (meanStress / wallTarget - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff();
        double const threshold = targets_.kineticEnergyThreshold * wallTarget / targets_.confiningStress;
        bool const quiet = holding && error <= targets_.stressTolerance && normalizedKE <= threshold;
        if (!quiet) return Action::goOn;
        if (stage_ == 1) {
            stage_ = 2;
            return Action::unload;
        }
        return wallTarget == targets_.confiningStress ? Action::done : Action::goOn;
    }

private:
    CompactionTargets targets_;
    int stage_;
};

}  // namespace dem::setup
