#pragma once
/// \file SolidFluidBoundary.hpp
/// The solid-like / fluid-like boundary by the paper's 5 % rule (section 3.1): "The boundary
/// line marks the end of the solid-like region if the velocity in this region is larger than 5%
/// as compared to a layer just below this line." Three readings of it (BoundaryRule::criterion,
/// `criterion` in layerProfileDict; docs/physics.md 4.9.2): neighbourRatio, the rule as read
/// below; plugVelocity and shearRate, further below. Each grows the solid-like region down from
/// the free surface and stops at the first layer that breaks it.
///
/// neighbourRatio:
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
/// solid-like (solidFraction 1/n). Its step is relative to the local velocity, so it has a floor:
/// it calls 0.30 of a no-slip Bagnold profile solid-like (of 20 layers, those whose velocity
/// differs from the one below by less than 5 % of it), and all of a profile sheared slowly from a
/// fast base.
///
/// plugVelocity: the top layer is the plug; going down, layer k joins while its velocity is within
/// the threshold of the plug's mean so far, |v_k - mean| <= threshold |mean| (or within
/// minDifference). A Bagnold profile keeps its top 0.15 (20 layers: those within about 5 % of
/// the surface velocity); a plug over a shear zone, the plug.
///
/// shearRate: the local shear rate of each layer, a centred difference over the layers around it
/// (one-sided at the top and the bottom), against the largest over the flow; going down from the
/// surface, layer k is solid-like while its rate is at most threshold times the largest (or its
/// velocity step over a layer at most minDifference). A Bagnold profile's shear rate falls to
/// zero only at the surface: at most its top layer is solid-like (none of 20 layers); a plug over
/// a shear zone keeps the plug to within one layer (the plug's lowest layer sees half the step
/// below it); a flow sheared uniformly has no solid-like layer (solidFraction 0).

#include "dem/post/LayerGrid.hpp"

#include <vector>

namespace dem::post {

enum class BoundaryCriterion { neighbourRatio, plugVelocity, shearRate };

/// The criterion's name in layerProfileDict (neighbourRatio, plugVelocity, shearRate).
char const* criterionName(BoundaryCriterion c);

struct BoundaryRule {
    double threshold = 0.05;    ///< the relative velocity step that ends the plug (the paper's 5 %)
    double minDifference = 0.0; ///< the smallest velocity step that counts [m/s]
    BoundaryCriterion criterion = BoundaryCriterion::neighbourRatio;
};

struct Regions {
    int firstSolidLayer = 0;   ///< the lowest solid-like layer (0: the whole flow is solid-like; n: none is)
    bool boundaryFound = false;  ///< a layer broke the plug (firstSolidLayer > 0)
    double boundaryZ = 0;      ///< the boundary line [m]: grid.lower(firstSolidLayer)
    double solidFraction = 1;  ///< solid-like thickness over the flow height, (n - k) / n
    bool isSolid(int layer) const { return layer >= firstSolidLayer; }
};

/// Applies the rule to the layers' down-slope velocities `vx` (one per layer of `grid`, bottom
/// to top). std::invalid_argument if the sizes differ.
Regions findRegions(std::vector<double> const& vx, LayerGrid const& grid, BoundaryRule const& rule);

}  // namespace dem::post
