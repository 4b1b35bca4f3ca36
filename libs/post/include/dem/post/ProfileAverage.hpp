#pragma once
/// \file ProfileAverage.hpp
/// Profiles averaged over several time folders, layer by layer (layer k of each frame is the
/// same fraction of that frame's flow height), with the standard error of each mean,
/// s / sqrt(n) (s the sample standard deviation over the n frames). The regions of the average
/// come from the averaged down-slope velocities, by the same rule.

#include "dem/post/FrameProfile.hpp"

#include <vector>

namespace dem::post {

/// A mean over frames and its standard error.
struct MeanAndError {
    double mean = 0;
    double error = 0;  ///< s / sqrt(n); NaN for one frame
};

/// The averaged quantities of one layer; velocities and temperatures are already normalised
/// (by sqrt(g <d>) and g <d>) frame by frame.
struct AveragedLayer {
    MeanAndError z, zByD, packingFraction, vx, vxNorm, vNorm, temperatureNorm, coordination;
};

struct ProfileAverage {
    std::vector<double> times;          ///< the frames averaged
    std::vector<AveragedLayer> layers;  ///< bottom to top
    FlowExtent extent;                  ///< the mean base, surface and bulk packing fraction
    MeanAndError surfaceZ, flowHeight, surfaceVelocityNorm;
    LayerGrid grid;                     ///< over the mean extent
    Regions regions;                    ///< from the mean vx
    SampleMeans means;                  ///< of the first frame
    double velocityUnit = 0;            ///< of the first frame

    /// The layers' mean down-slope velocities, bottom to top.
    std::vector<double> vx() const;
};

/// Mean and standard error of `values` (NaN values are left out).
MeanAndError meanAndError(std::vector<double> const& values);

/// Averages frames that share their layer count. std::invalid_argument if `frames` is empty or
/// their layer counts differ.
ProfileAverage averageProfiles(std::vector<FrameProfile> const& frames, LayerProfileSettings const& settings);

}  // namespace dem::post
