#pragma once
/// \file FrameProfile.hpp
/// One time folder analysed as layerProfile does it: the sample's means, the cross-section, the
/// flow's extent, the layers, their averages and the solid-like / fluid-like regions. forcePdf
/// calls the same function when layerProfile has not written the regions of a time.

#include "dem/core/Box.hpp"
#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"
#include "dem/post/CrossSection.hpp"
#include "dem/post/FlowExtent.hpp"
#include "dem/post/LayerAverages.hpp"
#include "dem/post/LayerGrid.hpp"
#include "dem/post/LayerProfileSettings.hpp"
#include "dem/post/SampleMeans.hpp"
#include "dem/post/SolidFluidBoundary.hpp"

#include <vector>

namespace dem::post {

struct FrameProfile {
    double time = 0;             ///< s
    double gravity = 0;          ///< g [m/s^2]
    SampleMeans means;           ///< <d>, <m> of the mobile grains
    double velocityUnit = 0;     ///< sqrt(g <d>) [m/s]
    CrossSection section;
    FlowExtent extent;
    LayerGrid grid;
    std::vector<LayerAverages> layers;
    Regions regions;
    bool hasContacts = false;    ///< coordination numbers were counted
    double normalizedKE = 0;     ///< <m v^2/2> / (<m> g <d>/2) of the mobile grains

    /// The down-slope (x) velocity of each layer [m/s].
    std::vector<double> vx() const;
    /// The top layer's down-slope velocity over sqrt(g <d>): the paper's free-surface velocity.
    double surfaceVelocityNorm() const;
};

/// Analyses one frame. p.mass must be set; `contacts` may be null (no coordination numbers).
/// `gravity` is g > 0. std::invalid_argument when the frame cannot be analysed (no mobile grain,
/// nothing above the base, a contact naming an unknown grain, g <= 0).
FrameProfile profileFrame(ParticleArrays const& p, ContactArrays const* contacts, Box const& box, double gravity,
                          LayerProfileSettings const& settings, double time = 0.0);

}  // namespace dem::post
