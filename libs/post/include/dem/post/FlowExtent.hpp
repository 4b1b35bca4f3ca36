#pragma once
/// \file FlowExtent.hpp
/// Where the flow is: from the top of the rough base to the free surface (issue 5).
///
/// **Top of the base** (`baseZ`): the fixed grains (fixed == 1) form the base. By default it is
/// the mean height of their tops, mean(z_i + R_i) (`BaseSurface::meanTop`); `highestTop` takes
/// max(z_i + R_i) instead. With no fixed grain, the lowest bottom of any grain, min(z_i - R_i).
///
/// **Free surface** (`surfaceZ`): the coarse-grained packing fraction
///     phi_d(z) = (volume of all grains inside the slab [z - <d>/2, z + <d>/2]) / (A <d>)
/// (exact sphere-slab volumes, A the cross-section) is sampled every <d>/4 from
/// z = baseZ + <d>/2 up past the highest grain top. Its largest sample is the bulk packing
/// fraction phi_bulk. Scanning down from the top, the free surface is the first height where
/// phi_d reaches phi_bulk / 2, located between two samples by bisection on phi_d itself.
/// For layers of touching spheres on a lattice this is exactly the top of the top layer (the
/// slab centred there holds half of each top sphere, and phi_bulk is the lattice's), and a few
/// grains bouncing above the surface do not move it: a slab holding them is far below half full.

#include "dem/core/ParticleArrays.hpp"

namespace dem::post {

enum class BaseSurface {
    meanTop,    ///< mean(z + R) over the fixed grains (default)
    highestTop  ///< max(z + R) over the fixed grains
};

struct FlowExtent {
    double baseZ = 0;                ///< top of the base [m]
    double surfaceZ = 0;             ///< free surface [m]
    double bulkPackingFraction = 0;  ///< phi_bulk: the largest phi_d above the base
    double height() const { return surfaceZ - baseZ; }  ///< flow height H [m]
};

/// The top of the base (see the file comment).
double baseHeight(ParticleArrays const& p, BaseSurface base);

/// phi_d: the packing fraction of all grains inside the slab [lower, upper] over the area
/// `area` (exact sphere-slab volumes).
double slabPackingFraction(ParticleArrays const& p, double area, double lower, double upper);

/// The flow's extent (see the file comment). `meanDiameter` is <d>, `area` the cross-section.
/// std::invalid_argument if p is empty, the area or <d> is not positive, or no grain lies above
/// the base.
FlowExtent findFlowExtent(ParticleArrays const& p, double area, double meanDiameter,
                          BaseSurface base = BaseSurface::meanTop);

}  // namespace dem::post
