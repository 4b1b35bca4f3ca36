#pragma once
/// \file ForceSamples.hpp
/// The contact forces of one time folder, normalised by <m> g and sorted into the solid-like
/// and fluid-like regions (paper section 3.2). A contact belongs to the region of its midpoint
/// height (z_i + z_j) / 2: solid-like at or above the boundary line, fluid-like below it. When
/// the whole flow is solid-like (the boundary at the top of the base), every contact is, those
/// with the base included.

#include "dem/core/ContactArrays.hpp"
#include "dem/core/ParticleArrays.hpp"

#include <array>
#include <vector>

namespace dem::post {

struct ContactForce {
    double normal = 0;      ///< f_n / (<m> g): > 0 compressive, < 0 tensile
    double tangential = 0;  ///< |f_t| / (<m> g)
    double midpointZ = 0;   ///< (z_i + z_j) / 2 [m]
    std::array<GrainId, 2> ids{0, 0};
    bool bridge = false;
};

struct ForceSamples {
    std::vector<ContactForce> solid;  ///< solid-like region
    std::vector<ContactForce> fluid;  ///< fluid-like region

    /// Appends another frame's samples (pooling for -average).
    void append(ForceSamples const& other);
};

/// The contacts of c, normalised by `forceUnit` (<m> g > 0) and split at `boundaryZ` (with
/// `baseZ`, the top of the base). std::invalid_argument for an unknown grain id or forceUnit <= 0.
ForceSamples splitByRegion(ParticleArrays const& p, ContactArrays const& c, double baseZ, double boundaryZ,
                           double forceUnit);

}  // namespace dem::post
