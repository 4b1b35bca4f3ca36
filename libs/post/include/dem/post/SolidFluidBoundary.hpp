#pragma once
/// \file SolidFluidBoundary.hpp
/// The solid-like / fluid-like boundary by the paper's 5 % rule (section 3.1): "The boundary
/// line marks the end of the solid-like region if the velocity in this region is larger than 5%
/// as compared to a layer just below this line."
///
/// Reading (docs/physics.md 4.9.2): the solid-like region is the plug at the top of the flow, which
/// moves almost as one body; the fluid-like region is the sheared flow beneath it, down to the
/// base. Scanning the layers down from the free surface, k = n-1, n-2, ..., 1, the plug ends at
/// the first layer k whose down-slope velocity exceeds that of the layer just below it by more
/// than the threshold:
///     v_k - v_{k-1} > threshold * |v_{k-1}|   and   v_k - v_{k-1} > minDifference.
/// Layer k is the lowest solid-like layer; the boundary line is its bottom, the line between
/// layers k-1 and k. Layers k..n-1 are solid-like, 0..k-1 fluid-like. When no layer breaks the
/// plug, the whole flow is solid-like and the boundary is the top of the base.
///
/// The second condition (an absolute floor, 0 for the literal rule) keeps a bed at rest, whose
/// layer velocities are noise about zero, wholly solid-like, as the paper describes the start of
/// the flow. A layer whose velocity is NaN (no mobile grain) never marks the boundary. The rule
/// resolves H / n: a plug over a shear zone whose top layer is within the threshold of the plug
/// gets its boundary one layer lower. In a flow sheared up to the surface the top layer alone is
/// solid-like (solidFraction 1/n).

#include "dem/post/LayerGrid.hpp"

#include <vector>

namespace dem::post {

struct BoundaryRule {
    double threshold = 0.05;    ///< the relative velocity step that ends the plug (the paper's 5 %)
    double minDifference = 0.0; ///< the smallest velocity step that counts [m/s]
};

struct Regions {
    int firstSolidLayer = 0;   ///< the lowest solid-like layer (0: the whole flow is solid-like)
    bool boundaryFound = false;  ///< a layer broke the plug (firstSolidLayer > 0)
    double boundaryZ = 0;      ///< the boundary line [m]: grid.lower(firstSolidLayer)
    double solidFraction = 1;  ///< solid-like thickness over the flow height, (n - k) / n
    bool isSolid(int layer) const { return layer >= firstSolidLayer; }
};

/// Applies the rule to the layers' down-slope velocities `vx` (one per layer of `grid`, bottom
/// to top). std::invalid_argument if the sizes differ.
Regions findRegions(std::vector<double> const& vx, LayerGrid const& grid, BoundaryRule const& rule);

}  // namespace dem::post
